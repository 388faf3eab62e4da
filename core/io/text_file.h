#pragma once
//! Whole small text files, read and written with the checks every document file needs: a
//! regular file, a size limit, and a write that is read back before it counts as done.

#include <cstddef>
#include <string>

namespace rrr {

//! Reads a regular file of at most `maxBytes`; throws RobotError (field "file") naming the
//! path when it is a directory or device, cannot be opened or read, or is larger. `what`
//! names the kind of file in that last message ("a session file").
std::string readTextFile(const std::string& path, std::size_t maxBytes, const char* what);

//! Writes `bytes` to `path` (replacing it), then reads the file back: throws RobotError
//! (field "file") when it cannot be written or does not hold exactly `bytes` afterwards.
void writeTextFileVerified(const std::string& path, const std::string& bytes);

}  // namespace rrr
