#include "text_file.h"

#include "kinematics/robot.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace rrr {

std::string readTextFile(const std::string& path, std::size_t maxBytes, const char* what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' is a directory, not %2"), {path, what});
    // Devices and pipes would be read forever or block: only regular files.
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' is not a regular file"), {path});
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "cannot open '%1'"), {path});
    std::string text(maxBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad()) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "cannot read '%1'"), {path});
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes)
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' is too large for %2"), {path, what});
    return text;
}

void writeTextFileVerified(const std::string& path, const std::string& bytes) {
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        if (!out) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "cannot write '%1'"), {path});
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "cannot write '%1'"), {path});
    }
    std::ifstream in(path, std::ios::binary);
    std::string back(bytes.size() + 1, '\0');
    in.read(back.data(), static_cast<std::streamsize>(back.size()));
    back.resize(in ? back.size() : static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    if (in.bad() || back != bytes)
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' does not read back as written"), {path});
}

}  // namespace rrr
