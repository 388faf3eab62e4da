#include "image.h"
#include "image_cv.h"

#include <opencv2/imgcodecs.hpp>

#include <cstring>
#include <stdexcept>

namespace rrr::vision {

Image::Image(int width, int height, PixelFormat format, std::size_t stride, std::shared_ptr<const std::uint8_t> pixels)
    : m_width(width), m_height(height), m_format(format), m_stride(stride), m_pixels(std::move(pixels)) {
    if (width < 0 || height < 0) throw std::invalid_argument("image: negative size");
    if (empty()) {
        *this = Image();
        return;
    }
    if (stride < static_cast<std::size_t>(width) * static_cast<std::size_t>(bytesPerPixel(format)))
        throw std::invalid_argument("image: stride shorter than a row");
    if (!m_pixels) throw std::invalid_argument("image: no pixels");
}

Image Image::copyOf(int width, int height, PixelFormat format, const std::uint8_t* pixels, std::size_t stride) {
    if (width <= 0 || height <= 0) return {};
    const std::size_t rowBytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(bytesPerPixel(format));
    if (!pixels || stride < rowBytes) throw std::invalid_argument("image: stride shorter than a row, or no pixels");
    const std::shared_ptr<std::uint8_t[]> copy(new std::uint8_t[rowBytes * static_cast<std::size_t>(height)]);
    for (int y = 0; y < height; ++y)
        std::memcpy(copy.get() + static_cast<std::size_t>(y) * rowBytes, pixels + static_cast<std::size_t>(y) * stride, rowBytes);
    return Image(width, height, format, rowBytes, std::shared_ptr<const std::uint8_t>(copy, copy.get()));
}

cv::Mat matOf(const Image& image) {
    if (image.empty()) return {};
    const int type = image.format() == PixelFormat::Grey8 ? CV_8UC1 : CV_8UC3;
    // cv::Mat has no read-only header: the const is the caller's to keep (see image_cv.h).
    return cv::Mat(image.height(), image.width(), type, const_cast<std::uint8_t*>(image.data()), image.stride());
}

Image imageOf(const cv::Mat& mat) {
    if (mat.empty()) return {};
    if (mat.type() != CV_8UC1 && mat.type() != CV_8UC3)
        throw std::invalid_argument("image: expected an 8-bit grey or BGR matrix, got type " + std::to_string(mat.type()));
    if (mat.dims != 2) throw std::invalid_argument("image: expected a two-dimensional matrix");
    // The matrix header holds a reference on its pixels for as long as the image lives.
    const auto keep = std::make_shared<const cv::Mat>(mat);
    return Image(mat.cols, mat.rows, mat.type() == CV_8UC1 ? PixelFormat::Grey8 : PixelFormat::Bgr8, mat.step[0],
                 std::shared_ptr<const std::uint8_t>(keep, keep->ptr<std::uint8_t>(0)));
}

Image readImage(const std::string& path, ReadAs as) {
    try {
        return imageOf(cv::imread(path, as == ReadAs::Grey ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR));
    } catch (const cv::Exception&) {
        return {};
    }
}

std::optional<std::string> writeImage(const Image& image, const std::string& path) {
    if (image.empty()) return path + ": no image to write";
    try {
        if (!cv::imwrite(path, matOf(image))) return path + ": cannot be written";
        const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
        if (back.cols != image.width() || back.rows != image.height()) return path + ": written, but does not read back";
    } catch (const cv::Exception& e) {
        return path + ": cannot be written (" + e.msg + ")";
    }
    return std::nullopt;
}

}  // namespace rrr::vision
