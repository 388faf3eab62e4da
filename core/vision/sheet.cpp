#include "sheet.h"
#include "kinematics/number_text.h"

#include "image_cv.h"
#include "markers.h"

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rrr::vision {

namespace {

constexpr double kPageW = 210, kPageH = 297, kMargin = 12;  // A4 [mm]
constexpr int kCells = 6;                                    // 4×4 bits and a black border

std::string number(double v, int decimals = 1) { return numberText(v, decimals); }

// The black cells of a marker of side `side` with its top-left corner at (x, y).
void addMarker(SheetPage& page, int id, double x, double y, double side) {
    cv::Mat bits;
    cv::aruco::drawMarker(markerDictionary(), id, kCells, bits, 1);
    const double cell = side / kCells;
    for (int r = 0; r < kCells; ++r)
        for (int c = 0; c < kCells; ++c)
            if (bits.at<uchar>(r, c) < 128) page.rects.push_back({x + c * cell, y + r * cell, cell, cell});
    page.markerIds.push_back(id);
}

void addScaleBar(SheetPage& page) {
    const double y = kPageH - kMargin - 2;
    page.rects.push_back({kMargin, y, 100, 2});
    page.texts.push_back({kMargin, y - 2, 2.5, "100 mm: print at 100 % (no fit to page) and check this bar"});
}

}  // namespace

Sheet markerSheet(const CameraSetup& setup, double mmPerUnit) {
    if (!(mmPerUnit > 0) || !std::isfinite(mmPerUnit)) throw SetupError("mm per unit", "must be positive");
    struct Item {
        int id;
        double side;
        std::string label;
    };
    std::vector<Item> items;
    for (const BaseMarker& m : setup.baseMarkers)
        items.push_back({m.id, m.size * mmPerUnit, "base " + std::to_string(m.id) + ", " + number(m.size * mmPerUnit) + " mm"});
    for (const PlatformMarker& m : setup.platformMarkers)
        items.push_back({m.id, m.size * mmPerUnit, "platform " + std::to_string(m.id) + ", " + number(m.size * mmPerUnit) + " mm"});
    Sheet sheet;
    sheet.widthMm = kPageW;
    sheet.heightMm = kPageH;
    const double usableW = kPageW - 2 * kMargin, usableH = kPageH - 2 * kMargin - 12;  // room for the scale bar
    double x = kMargin, y = kMargin, rowH = 0;
    sheet.pages.emplace_back();
    for (const Item& it : items) {
        const double cell = it.side / kCells;
        const double boxW = it.side + 2 * cell, boxH = it.side + 2 * cell + 6;  // margin of one cell, label
        if (boxW > usableW || boxH > usableH)
            throw SetupError("size", "marker " + std::to_string(it.id) + " (" + number(it.side) +
                                         " mm) does not fit on an A4 page; print it at a smaller size");
        if (x + boxW > kMargin + usableW) {
            x = kMargin;
            y += rowH + 4;
            rowH = 0;
        }
        if (y + boxH > kMargin + usableH) {
            addScaleBar(sheet.pages.back());
            sheet.pages.emplace_back();
            x = kMargin;
            y = kMargin;
            rowH = 0;
        }
        addMarker(sheet.pages.back(), it.id, x + cell, y + cell, it.side);
        sheet.pages.back().texts.push_back({x + cell, y + boxH - 1.5, 2.5, it.label});
        x += boxW + 4;
        rowH = std::max(rowH, boxH);
    }
    addScaleBar(sheet.pages.back());
    return sheet;
}

Sheet charucoSheet(int cols, int rows, double squareMm, double markerMm) {
    if (cols < 3 || rows < 3 || cols > 40 || rows > 40) throw std::invalid_argument("board: COLS and ROWS must be 3..40");
    if (cols * rows / 2 > kDictionaryMarkers)
        throw std::invalid_argument("board: " + std::to_string(cols) + "x" + std::to_string(rows) + " needs " +
                                    std::to_string(cols * rows / 2) + " markers, DICT_4X4_50 has 50");
    if (!(squareMm > 0) || !std::isfinite(squareMm) || squareMm > 1000) throw std::invalid_argument("square: must be positive, at most 1000 mm");
    if (!(markerMm > 0) || !(markerMm <= 0.9 * squareMm))
        throw std::invalid_argument("marker: must be positive and at most 0.9 of the square");
    const auto board = cv::aruco::CharucoBoard::create(cols, rows, static_cast<float>(squareMm), static_cast<float>(markerMm),
                                                       markerDictionary());
    // OpenCV's own drawing decides which squares are black and where each marker sits; it is
    // read back cell by cell, so that the vector sheet is the very board the detector expects.
    constexpr int kPx = 120;  // per square
    cv::Mat img;
    board->draw(cv::Size(cols * kPx, rows * kPx), img, 0, 1);
    Sheet sheet;
    const double boardW = cols * squareMm, boardH = rows * squareMm;
    sheet.widthMm = std::max(kPageW, boardW + 30);
    sheet.heightMm = std::max(kPageH, boardH + 45);
    SheetPage page;
    const double x0 = (sheet.widthMm - boardW) / 2, y0 = 15;
    const double markerPx = kPx * markerMm / squareMm, cellPx = markerPx / kCells, offPx = (kPx - markerPx) / 2;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const bool black = img.at<uchar>(r * kPx + 2, c * kPx + 2) < 128;
            if (black) {
                page.rects.push_back({x0 + c * squareMm, y0 + r * squareMm, squareMm, squareMm});
                continue;
            }
            const double cell = markerMm / kCells, mx = x0 + c * squareMm + (squareMm - markerMm) / 2,
                         my = y0 + r * squareMm + (squareMm - markerMm) / 2;
            for (int i = 0; i < kCells; ++i)
                for (int j = 0; j < kCells; ++j) {
                    const int px = static_cast<int>(c * kPx + offPx + (j + 0.5) * cellPx);
                    const int py = static_cast<int>(r * kPx + offPx + (i + 0.5) * cellPx);
                    if (img.at<uchar>(py, px) < 128) page.rects.push_back({mx + j * cell, my + i * cell, cell, cell});
                }
        }
    page.markerIds = board->ids;
    page.texts.push_back({x0, y0 + boardH + 8, 3,
                          "ChArUco " + std::to_string(cols) + "x" + std::to_string(rows) + ", square " + number(squareMm, 2) +
                              " mm, marker " + number(markerMm, 2) + " mm, DICT_4X4_50"});
    const double barY = y0 + boardH + 14;
    page.rects.push_back({x0, barY, 100, 2});
    page.texts.push_back({x0, barY + 7, 2.5, "100 mm: print at 100 % (no fit to page) and check this bar"});
    sheet.pages.push_back(page);
    return sheet;
}

Image rasterise(const Sheet& sheet, int page, double dpi) {
    const double k = dpi / 25.4;  // px per mm
    cv::Mat img(static_cast<int>(std::lround(sheet.heightMm * k)), static_cast<int>(std::lround(sheet.widthMm * k)), CV_8U,
                cv::Scalar(255));
    const SheetPage& p = sheet.pages.at(static_cast<std::size_t>(page));
    for (const SheetRect& r : p.rects) {
        // Edges rounded to pixels one by one, so that adjacent cells share their edges.
        const int x0 = static_cast<int>(std::lround(r.x * k)), y0 = static_cast<int>(std::lround(r.y * k));
        const int x1 = static_cast<int>(std::lround((r.x + r.w) * k)), y1 = static_cast<int>(std::lround((r.y + r.h) * k));
        if (x1 > x0 && y1 > y0) img(cv::Rect(x0, y0, x1 - x0, y1 - y0) & cv::Rect(0, 0, img.cols, img.rows)).setTo(0);
    }
    for (const SheetText& t : p.texts) {
        const double scale = t.heightMm * k / 22.0;  // Hershey simplex caps are about 22 units at scale 1
        cv::putText(img, t.text, cv::Point(static_cast<int>(t.x * k), static_cast<int>(t.y * k)), cv::FONT_HERSHEY_SIMPLEX,
                    scale, cv::Scalar(0), std::max(1, static_cast<int>(scale * 1.5)), cv::LINE_AA);
    }
    return imageOf(img);
}

namespace {

std::uint32_t crc32(const unsigned char* data, std::size_t n, std::uint32_t crc = 0xffffffffu) {
    for (std::size_t i = 0; i < n; ++i) {
        crc ^= data[i];
        for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc;
}

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

// A PNG with a pHYs chunk (pixels per metre) after IHDR, so that viewers and printers know
// the resolution; OpenCV writes none.
std::vector<unsigned char> pngWithResolution(const cv::Mat& img, double dpi) {
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", img, png)) throw std::runtime_error("cannot encode the PNG");
    const std::size_t afterIhdr = 8 + 4 + 4 + 13 + 4;
    std::vector<unsigned char> chunk;
    const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
    const unsigned char type[4] = {'p', 'H', 'Y', 's'};
    chunk.insert(chunk.end(), type, type + 4);
    put32(chunk, ppm);
    put32(chunk, ppm);
    chunk.push_back(1);  // unit: metre
    std::vector<unsigned char> full;
    put32(full, 9);
    full.insert(full.end(), chunk.begin(), chunk.end());
    put32(full, crc32(chunk.data(), chunk.size()) ^ 0xffffffffu);
    png.insert(png.begin() + static_cast<std::ptrdiff_t>(afterIhdr), full.begin(), full.end());
    return png;
}

std::string pdfText(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '(' || c == ')' || c == '\\') out += '\\';
        out += (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
    }
    return out;
}

std::string pdf(const Sheet& sheet) {
    const double k = 72.0 / 25.4;  // pt per mm
    const double pw = sheet.widthMm * k, ph = sheet.heightMm * k;
    std::vector<std::string> objects;  // object i + 1
    const std::size_t n = sheet.pages.size();
    objects.push_back("<< /Type /Catalog /Pages 2 0 R >>");
    std::string kids;
    for (std::size_t i = 0; i < n; ++i) kids += std::to_string(4 + 2 * i) + " 0 R ";
    objects.push_back("<< /Type /Pages /Kids [" + kids + "] /Count " + std::to_string(n) + " >>");
    objects.push_back("<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>");
    for (std::size_t i = 0; i < n; ++i) {
        std::ostringstream content;
        content.precision(4);
        content << std::fixed << "0 g\n";
        for (const SheetRect& r : sheet.pages[i].rects)
            content << r.x * k << ' ' << ph - (r.y + r.h) * k << ' ' << r.w * k << ' ' << r.h * k << " re\n";
        content << "f\n";
        for (const SheetText& t : sheet.pages[i].texts)
            content << "BT /F1 " << t.heightMm * k * 1.4 << " Tf " << t.x * k << ' ' << ph - t.y * k << " Td ("
                    << pdfText(t.text) << ") Tj ET\n";
        const std::string stream = content.str();
        std::ostringstream page;
        page.precision(4);
        page << std::fixed << "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " << pw << ' ' << ph
             << "] /Resources << /Font << /F1 3 0 R >> >> /Contents " << 5 + 2 * i << " 0 R >>";
        objects.push_back(page.str());
        objects.push_back("<< /Length " + std::to_string(stream.size()) + " >>\nstream\n" + stream + "endstream");
    }
    std::string out = "%PDF-1.4\n";
    std::vector<std::size_t> offsets;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        offsets.push_back(out.size());
        out += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
    }
    const std::size_t xref = out.size();
    out += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
    for (std::size_t off : offsets) {
        char line[32];
        std::snprintf(line, sizeof line, "%010zu 00000 n \n", off);
        out += line;
    }
    out += "trailer\n<< /Size " + std::to_string(objects.size() + 1) + " /Root 1 0 R >>\nstartxref\n" + std::to_string(xref) +
           "\n%%EOF\n";
    return out;
}

void writeBytes(const std::string& path, const char* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    out.write(data, static_cast<std::streamsize>(size));
    out.close();
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

std::vector<std::string> writeSheet(const Sheet& sheet, const std::string& path, double dpi) {
    const auto dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".pdf") {
        const std::string bytes = pdf(sheet);
        writeBytes(path, bytes.data(), bytes.size());
        return {path};
    }
    if (ext != ".png") throw std::invalid_argument("out: must end in .pdf or .png");
    if (!(dpi >= 72 && dpi <= 2400)) throw std::invalid_argument("dpi: must be 72..2400");
    std::vector<std::string> written;
    for (std::size_t i = 0; i < sheet.pages.size(); ++i) {
        const std::string name = i == 0 ? path : path.substr(0, dot) + "-" + std::to_string(i + 1) + path.substr(dot);
        const Image page = rasterise(sheet, static_cast<int>(i), dpi);
        const auto bytes = pngWithResolution(matOf(page), dpi);
        writeBytes(name, reinterpret_cast<const char*>(bytes.data()), bytes.size());
        written.push_back(name);
    }
    return written;
}

}  // namespace rrr::vision
