#include "json_fields.h"

#include "json_error.h"
#include "kinematics/robot.h"  // RRR_TRANSLATE_NOOP, RobotError::fill

#include <cmath>
#include <set>

namespace rrr::json_fields {

using nlohmann::json;

FieldError::FieldError(std::string field, const char* problem, std::vector<std::string> args)
    : std::invalid_argument(field + ": " + RobotError::fill(problem, args)), m_field(std::move(field)), m_problem(problem),
      m_args(std::move(args)) {}

std::string FieldError::filledProblem() const { return RobotError::fill(m_problem, m_args); }

std::string keyField(const std::string& key) { return key.empty() ? "\"\"" : key; }

std::string child(const std::string& parent, const std::string& key) { return parent.empty() ? key : parent + "." + key; }

std::string item(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

namespace {

template <class Json>
Json parseStrictAs(std::string_view text) {
    std::vector<std::set<std::string>> keysAtDepth;
    const typename Json::parser_callback_t noDuplicates = [&](int depth, typename Json::parse_event_t event, Json& parsed) {
        if (depth > kMaxDepth)
            throw FieldError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "nested deeper than %1 levels"), {std::to_string(kMaxDepth)});
        if (event == Json::parse_event_t::object_start) keysAtDepth.emplace_back();
        else if (event == Json::parse_event_t::object_end && !keysAtDepth.empty()) keysAtDepth.pop_back();
        else if (event == Json::parse_event_t::key && !keysAtDepth.empty()) {
            const std::string key = parsed.template get<std::string>();
            if (!keysAtDepth.back().insert(key).second) throw FieldError(keyField(key), RRR_TRANSLATE_NOOP("rrr::RobotError", "given twice"));
        }
        return true;
    };
    try {
        return Json::parse(text.begin(), text.end(), noDuplicates);
    } catch (const typename Json::exception& e) {  // syntax errors and out-of-range numbers
        throw FieldError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "not valid JSON (%1)"), {io_detail::jsonErrorText(e)});
    }
}

}  // namespace

json parseStrict(std::string_view text) { return parseStrictAs<json>(text); }

nlohmann::ordered_json parseStrictOrdered(std::string_view text) { return parseStrictAs<nlohmann::ordered_json>(text); }

void onlyKeys(const json& object, const std::string& field, std::initializer_list<std::string_view> keys) {
    if (!object.is_object()) {
        if (field.empty()) throw FieldError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "must hold a JSON object"));
        throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a JSON object"));
    }
    for (auto it = object.begin(); it != object.end(); ++it) {
        bool known = false;
        for (std::string_view k : keys) known = known || it.key() == k;
        if (!known) throw FieldError(child(field, keyField(it.key())), RRR_TRANSLATE_NOOP("rrr::RobotError", "unknown key"));
    }
}

const json& member(const json& object, const std::string& parent, const char* key) {
    if (!object.contains(key)) throw FieldError(child(parent, key), RRR_TRANSLATE_NOOP("rrr::RobotError", "missing"));
    return object.at(key);
}

double number(const json& v, const std::string& field) {
    if (!v.is_number()) throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a number, got %1"), {v.type_name()});
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be finite"));
    return d;
}

double positive(const json& v, const std::string& field) {
    const double d = number(v, field);
    if (!(d > 0.0)) throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be positive"));
    return d;
}

int integer(const json& v, const std::string& field, int lo, int hi) {
    if (!v.is_number_integer()) throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be an integer, got %1"), {v.type_name()});
    // The parser stores non-negative numbers as unsigned: compared as such, so that one
    // past the signed range is not read wrapped round.
    bool inRange = false;
    if (v.is_number_unsigned()) {
        const unsigned long long u = v.get<unsigned long long>();
        inRange = hi >= 0 && u <= static_cast<unsigned long long>(hi) && (lo <= 0 || u >= static_cast<unsigned long long>(lo));
    } else {
        const long long i = v.get<long long>();
        inRange = i >= lo && i <= hi;
    }
    if (!inRange)
        throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be between %1 and %2"), {std::to_string(lo), std::to_string(hi)});
    return static_cast<int>(v.get<long long>());
}

bool boolean(const json& v, const std::string& field) {
    if (!v.is_boolean()) throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be true or false, got %1"), {v.type_name()});
    return v.get<bool>();
}

std::string text(const json& v, const std::string& field) {
    if (!v.is_string()) throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a string"));
    return v.get<std::string>();
}

const json& array(const json& v, const std::string& field, std::size_t n) {
    if (!v.is_array()) throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be an array of %1"), {std::to_string(n)});
    if (v.size() != n)
        throw FieldError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must have %1 entries, has %2"),
                         {std::to_string(n), std::to_string(v.size())});
    return v;
}

Vec2 point(const json& v, const std::string& field) {
    const json& a = array(v, field, 2);
    return {number(a[0], item(field, 0)), number(a[1], item(field, 1))};
}

}  // namespace rrr::json_fields
