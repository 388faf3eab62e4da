#pragma once
//! nlohmann::json's exception text without its tag, for messages shown to users.

#include <nlohmann/json.hpp>

#include <string>

namespace rrr::io_detail {

//! "[json.exception.parse_error.101] parse error at line 1, …" → "parse error at line 1, …".
inline std::string jsonErrorText(const nlohmann::json::exception& e) {
    std::string why = e.what();
    if (why.rfind("[json.exception.", 0) == 0 && why.find("] ") != std::string::npos)
        why = why.substr(why.find("] ") + 2);
    return why;
}

}  // namespace rrr::io_detail
