#pragma once
//! The samples file of `rrr calibrate` (core/io/samples_file.h) in the command's terms: read by
//! the identification, written by `rrr calibrate collect`, its problems naming the option.

#include "kinematics/calibration.h"

#include <string>
#include <vector>

namespace rrr::cli {

//! Reads a samples CSV; throws UsageError naming --samples and the line.
std::vector<CalibrationSample> readSamples(const std::string& path);
//! Writes samples (with their σ columns) under a `# comment` line and reads the file back;
//! throws UsageError naming --out when it cannot be written.
void writeSamples(const std::string& path, const std::vector<CalibrationSample>& samples, const std::string& comment);

//! `rrr calibrate collect`: samples taken automatically on a machine (calibrate_collect.cpp).
int runCalibrateCollect(const std::vector<std::string>& args);

}  // namespace rrr::cli
