#include "args.h"

#include "io/robot_file.h"
#include "kinematics/tool_point.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cctype>
#include <cstdlib>

namespace rrr::cli {

std::string printable(std::string_view text, bool keepNewlines) {
    static const char* kHex = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 && !(keepNewlines && c == '\n')) || c == 0x7f) {
            out.append("\\x").append(1, kHex[c >> 4]).append(1, kHex[c & 15]);
        } else if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                   static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
            // U+0080..U+009F in UTF-8: C1 controls (U+009B is CSI on some terminals).
            const auto d = static_cast<unsigned char>(text[++i]);
            out.append("\\u00").append(1, kHex[d >> 4]).append(1, kHex[d & 15]);
        } else {
            out.append(1, char(c));
        }
    }
    return out;
}

bool isModePattern(std::string_view text) {
    return text.size() == 3 && std::all_of(text.begin(), text.end(), [](char c) { return c == '+' || c == '-'; });
}

// The value quoted, shortened when it is long (a pasted file should not fill the terminal).
std::string quoted(const std::string& text) {
    constexpr std::size_t kShown = 60;
    // Built by appending (GCC 12 warns falsely on operator+ chains at -O3).
    std::string out(1, '\'');
    if (text.size() <= kShown) return out.append(printable(text)).append(1, '\'');
    return out.append(printable(std::string_view(text).substr(0, kShown)))
        .append("…' (")
        .append(std::to_string(text.size()))
        .append(" characters)");
}

WorkingMode parseMode(const std::string& text) {
    const auto m = WorkingMode::parse(text);
    if (!m) throw UsageError("--mode: expected three signs like +-+ (chains 1, 2, 3), got " + quoted(text));
    return *m;
}

double checkMagnitude(double v, double limit, const std::string& what, const char* limitText) {
    if (std::abs(v) > limit) throw UsageError(what + ": out of range (|value| must be at most " + limitText + ")");
    return v;
}

namespace {

// A decimal number as people type it: sign, digits, point, exponent. strtod alone would also
// take hexadecimal ("0x10") and leading blanks.
bool looksDecimal(const std::string& t) {
    std::size_t i = 0, digits = 0;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
    if (i < t.size() && t[i] == '.') ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
    if (digits == 0) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        std::size_t exp = 0;
        while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++exp;
        if (exp == 0) return false;
    }
    return i == t.size();
}

std::string trimmed(const std::string& t) {
    const auto b = t.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return t.substr(b, t.find_last_not_of(" \t") - b + 1);
}

}  // namespace

double parseNumber(const std::string& raw, const std::string& what) {
    const std::string text = trimmed(raw);
    const std::string lower = [&] {
        std::string l;
        for (char c : text) l += char(std::tolower(static_cast<unsigned char>(c)));
        return l;
    }();
    if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
        throw UsageError(what + ": expected a finite number, got " + quoted(raw));
    if (!looksDecimal(text)) throw UsageError(what + ": expected a number, got " + quoted(raw));
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end == begin || *end != '\0') throw UsageError(what + ": expected a number, got " + quoted(raw));
    // ERANGE also flags an underflow (1e-400, a denormal): that value is tiny, not wrong.
    if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) == HUGE_VAL))
        throw UsageError(what + ": number out of range, got " + quoted(raw));
    return v;
}

std::vector<double> parseNumbers(const std::string& text, std::size_t n, const std::string& what) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (parts.size() != n)
        throw UsageError(what + ": expected " + std::to_string(n) + " comma-separated numbers, got " +
                         quoted(text));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i)
        out.push_back(parseNumber(parts[i], what + " (value " + std::to_string(i + 1) + ")"));
    return out;
}

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& known,
           const std::vector<std::string>& flags)
    : m_flags() {
    auto isIn = [](const std::vector<std::string>& v, const std::string& k) {
        return std::find(v.begin(), v.end(), k) != v.end();
    };
    for (std::size_t i = 0; i < argv.size(); ++i) {
        std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0 || arg.size() < 3)
            throw UsageError("unexpected argument " + quoted(arg) + " (options start with --)");
        std::string key = arg.substr(2), value;
        bool inlineValue = false;
        if (const auto eq = key.find('='); eq != std::string::npos) {
            value = key.substr(eq + 1);
            key = key.substr(0, eq);
            inlineValue = true;
        }
        if (isIn(flags, key)) {
            if (inlineValue) throw UsageError("--" + key + " takes no value");
            if (isIn(m_flags, key)) throw UsageError("--" + key + " given twice");
            m_flags.push_back(key);
            continue;
        }
        if (!isIn(known, key)) throw UsageError("unknown option --" + key);
        if (m_values.count(key)) throw UsageError("--" + key + " given twice");
        if (!inlineValue) {
            // "--robot --json": the next option is not a value (negative numbers start with
            // a single '-'; write --key=--x for a value that really starts with "--"). A
            // working-mode pattern ("---", "--+") is always a value: no option is spelt so.
            if (i + 1 >= argv.size() || (argv[i + 1].rfind("--", 0) == 0 && !isModePattern(argv[i + 1])))
                throw UsageError("--" + key + " needs a value");
            value = argv[++i];
        }
        m_values[key] = value;
    }
}

bool Args::has(const std::string& key) const {
    return m_values.count(key) || std::find(m_flags.begin(), m_flags.end(), key) != m_flags.end();
}

const std::string& Args::required(const std::string& key) const {
    const auto it = m_values.find(key);
    if (it == m_values.end()) throw UsageError("--" + key + " is required");
    return it->second;
}

std::optional<std::string> Args::optional(const std::string& key) const {
    const auto it = m_values.find(key);
    if (it == m_values.end()) return std::nullopt;
    return it->second;
}

std::vector<double> Args::numbers(const std::string& key, std::size_t n) const {
    return parseNumbers(required(key), n, "--" + key);
}

double Args::number(const std::string& key) const { return parseNumber(required(key), "--" + key); }

std::vector<double> Args::bounded(const std::string& key, std::size_t n, double limit, const char* limitText) const {
    const auto v = numbers(key, n);
    for (std::size_t i = 0; i < n; ++i)
        checkMagnitude(v[i], limit, "--" + key + " (value " + std::to_string(i + 1) + ")", limitText);
    return v;
}

Pose Args::pose(const std::string& key) const {
    // Positions beyond 1e12 (in robot units, whatever they are) are typing errors.
    auto v = bounded(key, 3, 1e12, "1e12");
    checkMagnitude(v[2], kMaxAngleDeg, "--" + key + " (value 3, phi)", "1e6 degrees");
    return {v[0] + 0.0, v[1] + 0.0, degToRad(v[2])};
}

long Args::integer(const std::string& key) const {
    const std::string& text = required(key);
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || v <= 0)
        throw UsageError("--" + key + ": expected a positive integer, got " + quoted(text));
    return v;
}

Robot robotOption(const Args& a) {
    const Robot robot = resolveRobot(a.optional("robot").value_or("thesis"));
    return robotAtTool(robot, a.optional("tool").value_or(""));
}

}  // namespace rrr::cli
