#pragma once
//! Printable sheets at true scale: the setup's markers, and ChArUco boards for camera
//! calibration. A sheet is laid out once in millimetres and written as vector PDF or as PNG
//! at a given resolution (with its pHYs chunk set, so that printing at 100 % keeps the scale).

#include "camera_setup.h"

#include "image.h"

#include <string>
#include <vector>

namespace rrr::vision {

struct SheetRect {
    double x = 0, y = 0, w = 0, h = 0;  //!< black, from the page's top-left corner [mm]
};
struct SheetText {
    double x = 0, y = 0;  //!< baseline start [mm]
    double heightMm = 3;  //!< cap height, roughly
    std::string text;     //!< ASCII
};
struct SheetPage {
    std::vector<SheetRect> rects;
    std::vector<SheetText> texts;
    std::vector<int> markerIds;  //!< the markers on this page, for checking a written file
};
struct Sheet {
    double widthMm = 210, heightMm = 297;
    std::vector<SheetPage> pages;
};

//! Every marker of the setup at its size (robot units × `mmPerUnit`), with a white margin of
//! one cell, labelled, and a 100 mm scale bar per page, on A4 pages. Throws SetupError
//! ("size") when a marker does not fit on the page.
Sheet markerSheet(const CameraSetup& setup, double mmPerUnit);

//! A ChArUco board of cols × rows squares of `squareMm` with markers of `markerMm`
//! (DICT_4X4_50, ids from 0), as OpenCV lays it out, on one page with 15 mm margins.
//! Throws std::invalid_argument naming the bad value.
Sheet charucoSheet(int cols, int rows, double squareMm, double markerMm);

//! Writes a sheet; `path` ending in ".pdf" (vector) or ".png" (`dpi`, pages 2.. as
//! NAME-2.png …). Returns the files written; throws std::runtime_error when a file cannot
//! be written.
std::vector<std::string> writeSheet(const Sheet& sheet, const std::string& path, double dpi = 300);

//! One page rasterised at `dpi` (8-bit grey, white paper).
Image rasterise(const Sheet& sheet, int page, double dpi);

}  // namespace rrr::vision
