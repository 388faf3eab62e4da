#include "frame_quality.h"
#include "image_cv.h"
#include "kinematics/number_text.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace rrr::vision {

FrameQuality frameQuality(const Image& greyImage, const std::vector<DetectedMarker>& markers) {
    const cv::Mat grey = matOf(greyImage);
    FrameQuality q;
    cv::Mat mask(grey.size(), CV_8U, cv::Scalar(0));
    const cv::Rect frame(0, 0, grey.cols, grey.rows);
    for (const DetectedMarker& m : markers) {
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (const auto& c : m.corners) {
            x0 = std::min(x0, c.x());
            y0 = std::min(y0, c.y());
            x1 = std::max(x1, c.x());
            y1 = std::max(y1, c.y());
        }
        const double margin = std::max(x1 - x0, y1 - y0) / 3;
        const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(x0 - margin), static_cast<int>(y0 - margin)),
                                      cv::Point(static_cast<int>(x1 + margin) + 1, static_cast<int>(y1 + margin) + 1)) &
                             frame;
        if (!box.empty()) mask(box).setTo(255);
    }
    q.markerRegions = cv::countNonZero(mask) > 0;
    if (!q.markerRegions) mask.setTo(255);
    const double pixels = cv::countNonZero(mask);
    if (pixels < 1) return q;

    // Contrast from the histogram's 5 % and 95 % points.
    int hist[256] = {};
    for (int v = 0; v < grey.rows; ++v) {
        const uchar* g = grey.ptr<uchar>(v);
        const uchar* k = mask.ptr<uchar>(v);
        for (int u = 0; u < grey.cols; ++u)
            if (k[u]) ++hist[g[u]];
    }
    const auto level = [&](double fraction) {
        double seen = 0;
        for (int i = 0; i < 256; ++i) {
            seen += hist[i];
            if (seen >= fraction * pixels) return i;
        }
        return 255;
    };
    q.contrast = level(0.95) - level(0.05);
    q.clippedFraction = hist[255] / pixels;

    cv::Mat smooth, lap;
    cv::GaussianBlur(grey, smooth, cv::Size(0, 0), 1.0);
    cv::Laplacian(smooth, lap, CV_32F);
    cv::Scalar mean, dev;
    cv::meanStdDev(lap, mean, dev, mask);
    q.sharpness = q.contrast > 0 ? 1e4 * dev[0] * dev[0] / (q.contrast * q.contrast) : 0.0;
    return q;
}

FrameCheck checkFrame(const FrameQuality& q, const DetectorSettings& s) {
    // Over a whole frame of background the measures say nothing about the markers' edges.
    if (!q.markerRegions) return {};
    if (q.contrast < s.minContrast)
        return {FrameVerdict::TooDark, "frame too dark to trust: contrast " + numberText(q.contrast, 0) +
                                           " grey levels, below the " + numberText(s.minContrast, 0) + " of detector.min_contrast"};
    if (q.clippedFraction > s.maxClippedFraction)
        return {FrameVerdict::Overexposed, "frame overexposed: " + numberText(100 * q.clippedFraction, 1) +
                                               " % of the markers' pixels clipped at white, above the " +
                                               numberText(100 * s.maxClippedFraction, 1) + " % of detector.max_clipped_fraction"};
    if (q.sharpness < s.minSharpness)
        return {FrameVerdict::TooBlurred, "frame too blurred to trust: sharpness " + numberText(q.sharpness, 1) + ", below the " +
                                              numberText(s.minSharpness, 1) + " of detector.min_sharpness"};
    return {};
}

}  // namespace rrr::vision
