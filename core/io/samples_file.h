#pragma once
//! Calibration samples files (CSV, README: Robot calibration): what `rrr calibrate` and the
//! studio's robot calibration read, what `rrr calibrate collect` and the studio write.
//!
//! A header `t1,t3,t5,x,y,phi` or `t1,t3,t5,x,y,phi,sx,sy,sphi`, then one sample per line:
//! the crank angles as commanded [°], the measured pose [robot units, °] and optionally its
//! standard deviations [robot units, °]. Blanks around values are allowed; blank lines and
//! lines starting with `#` are skipped.

#include "kinematics/calibration.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rrr {

//! A samples file that cannot be read, parsed or written. what() is "FILE: line N (FIELD):
//! problem"; the parts are kept apart so that callers can phrase it their own way.
class SamplesError : public std::invalid_argument {
public:
    SamplesError(std::string file, int line, std::string field, int column, std::string problem);
    //! The file, or empty for text parsed on its own.
    const std::string& file() const { return m_file; }
    //! The line (1-based), 0 for a problem of the whole file.
    int line() const { return m_line; }
    //! The column named ("t3", "sphi"), "header", "file", or empty.
    const std::string& field() const { return m_field; }
    //! The value's position on its line (1-based), 0 when the problem is not one value's.
    int column() const { return m_column; }
    //! What is wrong, without the file and line.
    const std::string& problem() const { return m_problem; }

private:
    std::string m_file;
    int m_line;
    std::string m_field;
    int m_column;
    std::string m_problem;
};

//! More samples than this are refused (the identification's Jacobian is 3 rows per sample).
constexpr std::size_t kMaxSamples = 100000;

//! Parses a samples file's text; throws SamplesError naming `file` (may be empty), the line
//! and the column. An empty result is allowed (a header alone).
std::vector<CalibrationSample> parseSamplesCsv(std::string_view text, const std::string& file = {});
//! Reads a samples file (a regular file of at most 16 MiB) and parses it.
std::vector<CalibrationSample> loadSamplesFile(const std::string& path);

//! The text of a samples file: a `# comment` line (when `comment` is not empty; newlines in
//! it become blanks), the header with the σ columns, one line per sample (angles to 1e-6°,
//! lengths to 1e-6, σ to nine significant digits). The σ columns are written when every sample has a
//! covariance with positive variances, and left out otherwise (the reader refuses a σ of 0).
std::string samplesToCsv(const std::vector<CalibrationSample>& samples, const std::string& comment);
//! Writes samplesToCsv() and reads the file back (the same bytes, and as many samples that
//! parse); throws SamplesError (field "file") when it cannot.
void writeSamplesFile(const std::string& path, const std::vector<CalibrationSample>& samples, const std::string& comment);

}  // namespace rrr
