#pragma once
//! Reading written sheets back: what writeSheet() wrote must hold the sheet. A PDF is parsed
//! back (page count, page size, every black rectangle) and each page rasterised from what it
//! holds; a PNG is decoded (its size at the resolution, its pHYs chunk). On every page the
//! markers it should carry are then looked for with the detector that measures them.

#include "sheet.h"

#include <string>
#include <vector>

namespace rrr::vision {

//! What the read-back found.
struct SheetCheck {
    int pages = 0;    //!< pages (PDF pages or PNG files) read back
    int markers = 0;  //!< markers decoded, every one the sheet has
};

//! Checks `files` (as writeSheet() returned them for `sheet` at `dpi`); throws
//! std::runtime_error naming the file and what is wrong.
SheetCheck verifySheet(const std::vector<std::string>& files, const Sheet& sheet, double dpi = 300);

//! The pages of a PDF that writeSheet() wrote (black rectangles only, no texts); throws
//! std::runtime_error when the file is not one.
Sheet readSheetPdf(const std::string& path);

}  // namespace rrr::vision
