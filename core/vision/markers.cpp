#include "markers.h"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>

namespace rrr::vision {

namespace {

double sample(const cv::Mat& grey, double x, double y) {
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= grey.cols || y0 + 1 >= grey.rows) return std::nan("");
    const double fx = x - x0, fy = y - y0;
    const uchar* r0 = grey.ptr<uchar>(y0);
    const uchar* r1 = grey.ptr<uchar>(y0 + 1);
    return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// The marker's outline refined: each side's edge is located to sub-pixel accuracy at many
// points (where the profile across it crosses halfway between the black border and the
// white margin, which a symmetric blur does not move), a line is fitted through them, and the
// corners are the intersections of adjacent lines. An outer marker corner is an L, not a
// saddle point: corner-window refinement is pulled by the bits next to it (by up to a pixel
// on markers tens of pixels wide), the edges are not.
bool refineOutline(const cv::Mat& grey, std::array<Eigen::Vector2d, 4>& corners) {
    std::array<Eigen::Vector3d, 4> lines;  // a·x + b·y = c with (a, b) a unit normal
    const Eigen::Vector2d centre = (corners[0] + corners[1] + corners[2] + corners[3]) / 4;
    for (int s = 0; s < 4; ++s) {
        const Eigen::Vector2d p0 = corners[s], p1 = corners[(s + 1) % 4];
        const double length = (p1 - p0).norm();
        if (length < 8) return false;
        const Eigen::Vector2d along = (p1 - p0) / length;
        Eigen::Vector2d normal(-along.y(), along.x());
        if (normal.dot(p0 - centre) < 0) normal = -normal;  // outwards, towards the white margin
        // Stay within the black border cell (a sixth of the side) and the white margin.
        const double reach = std::min(4.0, 0.4 * length / 6.0);
        const double step = 0.25;
        const int steps = static_cast<int>(reach / step);
        std::vector<Eigen::Vector2d> edge;
        const int samples = std::clamp(static_cast<int>(length / 1.5), 6, 60);
        for (int i = 0; i < samples; ++i) {
            const double t = 0.15 + 0.7 * (i + 0.5) / samples;
            const Eigen::Vector2d base = p0 + t * length * along;
            std::vector<double> profile;
            for (int k = -steps; k <= steps; ++k) {
                const Eigen::Vector2d q = base + k * step * normal;
                profile.push_back(sample(grey, q.x(), q.y()));
            }
            const auto [lo, hi] = std::minmax_element(profile.begin(), profile.end());
            if (std::isnan(*lo) || std::isnan(*hi) || *hi - *lo < 20) continue;
            const double mid = (*lo + *hi) / 2;
            // The crossing nearest the outline's estimate, rising from dark to light.
            double best = 1e9;
            for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
                if (!(profile[k] < mid && profile[k + 1] >= mid)) continue;
                const double f = (mid - profile[k]) / (profile[k + 1] - profile[k]);
                const double off = (static_cast<double>(k) + f - steps) * step;
                if (std::abs(off) < std::abs(best)) best = off;
            }
            if (best < 1e8) edge.push_back(base + best * normal);
        }
        if (edge.size() < 4) return false;
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const auto& e : edge) mean += e;
        mean /= static_cast<double>(edge.size());
        Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
        for (const auto& e : edge) cov += (e - mean) * (e - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
        const Eigen::Vector2d n = eig.eigenvectors().col(0);  // across the line
        lines[s] = Eigen::Vector3d(n.x(), n.y(), n.dot(mean));
    }
    std::array<Eigen::Vector2d, 4> refined;
    for (int k = 0; k < 4; ++k) {
        // Corner k is where side k−1 (corner k−1 → k) meets side k (corner k → k+1).
        const Eigen::Vector3d& a = lines[(k + 3) % 4];
        const Eigen::Vector3d& b = lines[k];
        Eigen::Matrix2d m;
        m << a.x(), a.y(), b.x(), b.y();
        if (std::abs(m.determinant()) < 1e-6) return false;
        refined[k] = m.inverse() * Eigen::Vector2d(a.z(), b.z());
        if ((refined[k] - corners[k]).norm() > 3.0) return false;  // not the outline it started from
    }
    corners = refined;
    return true;
}

}  // namespace

cv::Ptr<cv::aruco::Dictionary> markerDictionary() {
    static const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    return dict;
}

std::vector<DetectedMarker> detectMarkers(const cv::Mat& image) {
    cv::Mat grey;
    if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
    else grey = image;
    if (grey.empty() || grey.depth() != CV_8U) return {};
    auto params = cv::aruco::DetectorParameters::create();
    // Sub-pixel corners: the pose accuracy rests on them. The window covers a few pixels
    // either side of a corner; markers are tens of pixels wide in a workspace-sized view.
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    params->cornerRefinementWinSize = 4;
    params->cornerRefinementMaxIterations = 50;
    params->cornerRefinementMinAccuracy = 0.005;
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(grey, markerDictionary(), corners, ids, params);
    std::map<int, int> seen;
    for (int id : ids) ++seen[id];
    std::vector<DetectedMarker> out;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (seen[ids[i]] != 1 || corners[i].size() != 4) continue;
        DetectedMarker m;
        m.id = ids[i];
        for (int k = 0; k < 4; ++k) m.corners[k] = Eigen::Vector2d(corners[i][k].x, corners[i][k].y);
        refineOutline(grey, m.corners);  // keeps the corner-window estimate where it cannot
        out.push_back(m);
    }
    std::sort(out.begin(), out.end(), [](const DetectedMarker& a, const DetectedMarker& b) { return a.id < b.id; });
    return out;
}

}  // namespace rrr::vision
