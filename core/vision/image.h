#pragma once
//! A camera frame as the rest of the program holds it: 8-bit grey or BGR pixels, shared and
//! never written once made, so that a frame passes from the camera's thread to the GUI's
//! without a copy and without OpenCV in the headers of whoever passes it on. Only
//! core/vision's own sources see it as a cv::Mat (image_cv.h).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace rrr::vision {

enum class PixelFormat {
    Grey8,  //!< one byte a pixel
    Bgr8,   //!< three bytes a pixel: blue, green, red (OpenCV's order)
};

//! Bytes a pixel of `format` takes.
constexpr int bytesPerPixel(PixelFormat format) { return format == PixelFormat::Grey8 ? 1 : 3; }

class Image {
public:
    //! An empty image (no pixels).
    Image() = default;
    //! `height` rows of `width` pixels, row y at `pixels` + y·`stride` bytes; `pixels` keeps
    //! alive whatever owns them. Throws std::invalid_argument for a negative size, a stride
    //! shorter than a row, or no pixels for a non-empty size.
    Image(int width, int height, PixelFormat format, std::size_t stride, std::shared_ptr<const std::uint8_t> pixels);
    //! A copy of pixels laid out as above.
    static Image copyOf(int width, int height, PixelFormat format, const std::uint8_t* pixels, std::size_t stride);

    bool empty() const { return m_width == 0 || m_height == 0; }
    int width() const { return m_width; }    //!< [px]
    int height() const { return m_height; }  //!< [px]
    PixelFormat format() const { return m_format; }
    //! Bytes from one row's start to the next's.
    std::size_t stride() const { return m_stride; }
    //! The first byte of row `y` (0 ≤ y < height()).
    const std::uint8_t* row(int y) const { return m_pixels.get() + static_cast<std::size_t>(y) * m_stride; }
    //! The first row; null when empty.
    const std::uint8_t* data() const { return m_pixels.get(); }

private:
    int m_width = 0, m_height = 0;
    PixelFormat m_format = PixelFormat::Grey8;
    std::size_t m_stride = 0;
    std::shared_ptr<const std::uint8_t> m_pixels;
};

//! How readImage() gives the pixels.
enum class ReadAs {
    Grey,    //!< converted to 8-bit grey
    Colour,  //!< 8-bit BGR (a grey file is expanded)
};

//! An image file (PNG, JPEG, BMP, TIFF, …) read as `as`; empty when it cannot be read or
//! decoded (a missing file, not a picture).
Image readImage(const std::string& path, ReadAs as);

//! Writes `image` to `path` (its format from the suffix: .png, .jpg, …) and reads the file
//! back: the reason when it cannot be written or does not read back at the image's size.
[[nodiscard]] std::optional<std::string> writeImage(const Image& image, const std::string& path);

}  // namespace rrr::vision
