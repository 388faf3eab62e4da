#pragma once
//! Checked readers of JSON fields, shared by the robot, session and camera setup files: each
//! takes the value and the field's name ("platform_markers[1].center") and returns it typed,
//! or throws FieldError naming the field and saying what is wrong.
//!
//! Each file format turns a FieldError into its own error (RobotError, vision::SetupError) at
//! its entry point, so the same mistake reads the same in every file.

#include "kinematics/types.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rrr::json_fields {

//! A field that is wrong. `problem()` is an English template with %1, %2… filled from
//! `args()` (context "rrr::RobotError" in the translation catalogue); what() is
//! "field: problem" filled in. `problem` must be a string literal (it is kept as a pointer).
class FieldError : public std::invalid_argument {
public:
    FieldError(std::string field, const char* problem, std::vector<std::string> args = {});
    const std::string& field() const { return m_field; }
    const char* problem() const { return m_problem; }
    const std::vector<std::string>& args() const { return m_args; }
    //! The problem with its arguments filled in, without the field.
    std::string filledProblem() const;

private:
    std::string m_field;
    const char* m_problem;
    std::vector<std::string> m_args;
};

//! A key as a field name: `""` for the empty key, which would leave the message without one.
std::string keyField(const std::string& key);
//! "parent.key", or "key" at the top level (`parent` empty).
std::string child(const std::string& parent, const std::string& key);
//! "field[i]".
std::string item(const std::string& field, std::size_t i);

//! The deepest nesting a document may have: deeper is no file of ours, and would make
//! recursive readers and writers of it run out of stack.
constexpr int kMaxDepth = 32;

//! Parses `text` as JSON, refusing a key given twice in one object (the parser would keep the
//! last one silently: in our files it is a mistake) and nesting deeper than kMaxDepth.
//! Field "file" for text that is not JSON; the repeated key for a key given twice.
nlohmann::json parseStrict(std::string_view text);
//! The same, keeping the members' order (for a file rewritten in part).
nlohmann::ordered_json parseStrictOrdered(std::string_view text);

//! Checks that `object` is an object whose keys are all among `keys`; `field` empty is the
//! whole file.
void onlyKeys(const nlohmann::json& object, const std::string& field, std::initializer_list<std::string_view> keys);
//! `object[key]`, or "missing" for the field `child(parent, key)`.
const nlohmann::json& member(const nlohmann::json& object, const std::string& parent, const char* key);

//! A finite number.
double number(const nlohmann::json& v, const std::string& field);
//! A finite number above 0.
double positive(const nlohmann::json& v, const std::string& field);
//! A whole number from `lo` to `hi`.
int integer(const nlohmann::json& v, const std::string& field, int lo, int hi);
bool boolean(const nlohmann::json& v, const std::string& field);
std::string text(const nlohmann::json& v, const std::string& field);
//! An array of exactly `n` entries.
const nlohmann::json& array(const nlohmann::json& v, const std::string& field, std::size_t n);
//! [x, y] of finite numbers.
Vec2 point(const nlohmann::json& v, const std::string& field);

}  // namespace rrr::json_fields
