#include "sheet_check.h"

#include "image_cv.h"
#include "markers.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rrr::vision {

namespace {

constexpr double kPtPerMm = 72.0 / 25.4;
// What the PDF's four decimals of a point and the PNG's whole pixels leave [mm].
constexpr double kPdfToleranceMm = 0.001;
// Pixels of the page rasterised from a PDF for decoding, at most: a large board is decoded at
// a lower resolution (its cells are large too).
constexpr double kMaxCheckPixels = 64e6;

std::string quote(const std::string& path) { return "'" + path + "'"; }

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string lowerExtension(const std::string& path) {
    const auto dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// A PDF as writeSheet() writes it: objects found through the cross-reference table.
class PdfReader {
public:
    PdfReader(std::string bytes, std::string path) : m_bytes(std::move(bytes)), m_path(std::move(path)) {}

    Sheet read() {
        if (m_bytes.rfind("%PDF-", 0) != 0) fail("does not read back as a PDF");
        readXref();
        const std::string pages = object(2);
        const std::size_t count = static_cast<std::size_t>(numberAfter(pages, "/Count", "the page count"));
        const std::vector<int> kids = references(pages, "/Kids");
        if (kids.size() != count) fail("lists " + std::to_string(kids.size()) + " pages but counts " + std::to_string(count));
        Sheet sheet;
        sheet.pages.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::string page = object(kids[i]);
            const auto box = page.find("/MediaBox [");
            if (box == std::string::npos) fail("page " + std::to_string(i + 1) + " has no /MediaBox");
            std::istringstream b(page.substr(box + 11));
            double x0 = -1, y0 = -1, w = 0, h = 0;
            b >> x0 >> y0 >> w >> h;
            if (!b || x0 != 0 || y0 != 0 || !(w > 0) || !(h > 0)) fail("page " + std::to_string(i + 1) + " has a bad /MediaBox");
            const double widthMm = w / kPtPerMm, heightMm = h / kPtPerMm;
            if (i == 0) {
                sheet.widthMm = widthMm;
                sheet.heightMm = heightMm;
            } else if (std::abs(widthMm - sheet.widthMm) > kPdfToleranceMm || std::abs(heightMm - sheet.heightMm) > kPdfToleranceMm) {
                fail("page " + std::to_string(i + 1) + " is not the size of page 1");
            }
            const std::vector<int> contents = references(page, "/Contents");
            if (contents.size() != 1) fail("page " + std::to_string(i + 1) + " has no single content stream");
            sheet.pages[i].rects = rectangles(stream(contents[0]), h);
        }
        return sheet;
    }

private:
    [[noreturn]] void fail(const std::string& why) const {
        throw std::runtime_error(quote(m_path) + " was written but " + why);
    }

    void readXref() {
        const auto at = m_bytes.rfind("startxref\n");
        if (at == std::string::npos) fail("has no startxref");
        std::size_t xref = 0;
        const char* p = m_bytes.data() + at + 10;
        if (std::from_chars(p, m_bytes.data() + m_bytes.size(), xref).ec != std::errc() || xref >= m_bytes.size() ||
            m_bytes.compare(xref, 5, "xref\n") != 0)
            fail("has no cross-reference table where startxref points");
        std::istringstream in(m_bytes.substr(xref + 5, 64));
        std::size_t first = 1, n = 0;
        in >> first >> n;
        if (!in || first != 0 || n < 2 || n > 1000000) fail("has a bad cross-reference table");
        const std::size_t entries = m_bytes.find('\n', xref + 5) + 1;
        if (entries + 20 * n > m_bytes.size()) fail("has a truncated cross-reference table");
        for (std::size_t i = 1; i < n; ++i) {
            std::size_t offset = 0;
            const char* e = m_bytes.data() + entries + 20 * i;
            if (std::from_chars(e, e + 10, offset).ec != std::errc() || offset >= m_bytes.size())
                fail("has a bad cross-reference entry " + std::to_string(i));
            m_offsets.push_back(offset);
        }
    }

    // The text between "N 0 obj\n" and "\nendobj".
    std::string object(int number) const {
        if (number < 1 || static_cast<std::size_t>(number) > m_offsets.size()) fail("has no object " + std::to_string(number));
        const std::size_t at = m_offsets[static_cast<std::size_t>(number - 1)];
        const std::string head = std::to_string(number) + " 0 obj\n";
        if (m_bytes.compare(at, head.size(), head) != 0) fail("object " + std::to_string(number) + " is not where listed");
        const std::size_t begin = at + head.size();
        const std::size_t end = m_bytes.find("\nendobj", begin);
        if (end == std::string::npos) fail("object " + std::to_string(number) + " does not end");
        return m_bytes.substr(begin, end - begin);
    }

    std::string stream(int number) const {
        const std::string obj = object(number);
        const std::size_t length = static_cast<std::size_t>(numberAfter(obj, "/Length", "a stream length"));
        const auto start = obj.find(">>\nstream\n");
        if (start == std::string::npos || start + 10 + length > obj.size() || obj.compare(start + 10 + length, 9, "endstream") != 0)
            fail("object " + std::to_string(number) + " is not a stream of its /Length");
        return obj.substr(start + 10, length);
    }

    double numberAfter(const std::string& text, const std::string& key, const std::string& what) const {
        const auto at = text.find(key + " ");
        double v = -1;
        if (at != std::string::npos) {
            std::istringstream in(text.substr(at + key.size() + 1));
            in >> v;
            if (!in) v = -1;
        }
        if (!(v >= 0)) fail("has no " + what);
        return v;
    }

    // "/Kids [4 0 R 6 0 R ]" or "/Contents 5 0 R": the object numbers.
    std::vector<int> references(const std::string& text, const std::string& key) const {
        const auto at = text.find(key + " ");
        if (at == std::string::npos) fail("has no " + key);
        std::string rest = text.substr(at + key.size() + 1);
        const bool list = !rest.empty() && rest[0] == '[';
        if (list) rest = rest.substr(1, rest.find(']') == std::string::npos ? 0 : rest.find(']') - 1);
        std::istringstream in(rest);
        std::vector<int> out;
        int n = 0, gen = 0;
        std::string r;
        while (in >> n >> gen >> r && r == "R") {
            out.push_back(n);
            if (!list) break;
        }
        return out;
    }

    // Every "x y w h re" of a page of height `heightPt`, back in millimetres from the top left.
    static std::vector<SheetRect> rectangles(const std::string& content, double heightPt) {
        std::vector<SheetRect> out;
        std::istringstream lines(content);
        std::string line;
        while (std::getline(lines, line)) {
            if (line.size() < 3 || line.compare(line.size() - 3, 3, " re") != 0) continue;
            std::istringstream in(line);
            double x = 0, y = 0, w = 0, h = 0;
            if (!(in >> x >> y >> w >> h)) continue;
            out.push_back({x / kPtPerMm, (heightPt - y - h) / kPtPerMm, w / kPtPerMm, h / kPtPerMm});
        }
        return out;
    }

    std::string m_bytes;
    std::string m_path;
    std::vector<std::size_t> m_offsets;  // of object i + 1
};

// The markers of `want` found in `image`; throws naming the first one missing.
int decodeMarkers(const cv::Mat& image, const std::vector<int>& want, const std::string& where) {
    std::set<int> found;
    for (const DetectedMarker& d : detectMarkers(image)) found.insert(d.id);
    for (int id : want)
        if (!found.count(id)) throw std::runtime_error("marker " + std::to_string(id) + " is not found in " + where + " read back");
    return static_cast<int>(want.size());
}

// A resolution at which the page's smallest rectangle (a marker cell) is about 6 px wide.
double checkDpi(const Sheet& sheet, int page) {
    double smallest = 1e9;
    for (const SheetRect& r : sheet.pages[static_cast<std::size_t>(page)].rects) smallest = std::min({smallest, r.w, r.h});
    double dpi = std::clamp(6 * 25.4 / smallest, 100.0, 600.0);
    const double pixels = sheet.widthMm * sheet.heightMm * (dpi / 25.4) * (dpi / 25.4);
    if (pixels > kMaxCheckPixels) dpi *= std::sqrt(kMaxCheckPixels / pixels);
    return dpi;
}

SheetCheck verifyPdf(const std::string& file, const Sheet& sheet) {
    const std::string bytes = readAll(file);
    PdfReader reader(bytes, file);
    const Sheet back = reader.read();
    const std::string name = quote(file);
    if (back.pages.size() != sheet.pages.size())
        throw std::runtime_error(name + " holds " + std::to_string(back.pages.size()) + " pages, the sheet " +
                                 std::to_string(sheet.pages.size()));
    if (std::abs(back.widthMm - sheet.widthMm) > kPdfToleranceMm || std::abs(back.heightMm - sheet.heightMm) > kPdfToleranceMm)
        throw std::runtime_error(name + " has pages of " + std::to_string(back.widthMm) + " x " + std::to_string(back.heightMm) +
                                 " mm, the sheet " + std::to_string(sheet.widthMm) + " x " + std::to_string(sheet.heightMm));
    SheetCheck check;
    for (std::size_t i = 0; i < sheet.pages.size(); ++i) {
        const auto& want = sheet.pages[i].rects;
        const auto& got = back.pages[i].rects;
        const std::string where = name + " page " + std::to_string(i + 1);
        if (got.size() != want.size())
            throw std::runtime_error(where + " holds " + std::to_string(got.size()) + " black rectangles, the sheet " +
                                     std::to_string(want.size()));
        for (std::size_t j = 0; j < want.size(); ++j) {
            const SheetRect &a = want[j], &b = got[j];
            if (std::abs(a.x - b.x) > kPdfToleranceMm || std::abs(a.y - b.y) > kPdfToleranceMm ||
                std::abs(a.w - b.w) > kPdfToleranceMm || std::abs(a.h - b.h) > kPdfToleranceMm)
                throw std::runtime_error(where + ": black rectangle " + std::to_string(j + 1) + " is not where the sheet has it");
        }
        // The page as the file draws it, decoded: the markers are what the detector will see.
        Sheet page = back;
        page.pages = {back.pages[i]};
        const Image raster = rasterise(page, 0, checkDpi(page, 0));
        check.markers += decodeMarkers(matOf(raster), sheet.pages[i].markerIds, where);
        ++check.pages;
    }
    return check;
}

// The pHYs chunk's pixels per metre, or -1 without one.
long pngPixelsPerMetre(const std::string& bytes) {
    const auto at = bytes.find("pHYs");
    if (at == std::string::npos || at + 13 > bytes.size()) return -1;
    unsigned long v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + 4 + static_cast<std::size_t>(i)]);
    return static_cast<long>(v);
}

SheetCheck verifyPng(const std::string& file, const Sheet& sheet, int page, double dpi) {
    const std::string name = quote(file);
    const cv::Mat back = cv::imread(file, cv::IMREAD_GRAYSCALE);
    if (back.empty()) throw std::runtime_error(name + " was written but cannot be read back");
    const double k = dpi / 25.4;
    const long w = std::lround(sheet.widthMm * k), h = std::lround(sheet.heightMm * k);
    if (back.cols != w || back.rows != h)
        throw std::runtime_error(name + " is " + std::to_string(back.cols) + " x " + std::to_string(back.rows) + " px, " +
                                 std::to_string(w) + " x " + std::to_string(h) + " expected at " + std::to_string(std::lround(dpi)) +
                                 " dpi");
    if (pngPixelsPerMetre(readAll(file)) != std::lround(dpi / 0.0254))
        throw std::runtime_error(name + " does not carry its resolution (pHYs) of " + std::to_string(std::lround(dpi)) + " dpi");
    SheetCheck check;
    check.pages = 1;
    check.markers = decodeMarkers(back, sheet.pages[static_cast<std::size_t>(page)].markerIds, name);
    return check;
}

}  // namespace

Sheet readSheetPdf(const std::string& path) { return PdfReader(readAll(path), path).read(); }

SheetCheck verifySheet(const std::vector<std::string>& files, const Sheet& sheet, double dpi) {
    if (files.empty()) throw std::runtime_error("no file was written");
    if (lowerExtension(files[0]) == ".pdf") {
        if (files.size() != 1) throw std::runtime_error("a PDF sheet is one file");
        return verifyPdf(files[0], sheet);
    }
    if (files.size() != sheet.pages.size())
        throw std::runtime_error(std::to_string(files.size()) + " pictures were written for " + std::to_string(sheet.pages.size()) +
                                 " pages");
    SheetCheck total;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const SheetCheck c = verifyPng(files[i], sheet, static_cast<int>(i), dpi);
        total.pages += c.pages;
        total.markers += c.markers;
    }
    return total;
}

}  // namespace rrr::vision
