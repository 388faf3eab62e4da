#include "io/json_fields.h"

#include <gtest/gtest.h>

#include <string>

using namespace rrr::json_fields;
using nlohmann::json;

namespace {

// what() of the FieldError that `read` throws, or "accepted".
template <class Read>
std::string failure(Read read) {
    try {
        read();
    } catch (const FieldError& e) {
        EXPECT_EQ(std::string(e.what()), e.field() + ": " + e.filledProblem());
        return e.what();
    }
    return "accepted";
}

}  // namespace

TEST(JsonFields, EachReaderNamesTheFieldAndWhatIsWrong) {
    EXPECT_EQ(failure([] { number(json("7"), "a.x"); }), "a.x: must be a number, got string");
    EXPECT_EQ(failure([] { positive(json(0.0), "size"); }), "size: must be positive");
    EXPECT_EQ(failure([] { positive(json(-1), "size"); }), "size: must be positive");
    EXPECT_EQ(failure([] { integer(json(4.5), "n", 0, 9); }), "n: must be an integer, got number");
    EXPECT_EQ(failure([] { integer(json(2), "n", 3, 255); }), "n: must be between 3 and 255");
    EXPECT_EQ(failure([] { integer(json(18446744073709551615ull), "n", 0, 49); }), "n: must be between 0 and 49");
    EXPECT_EQ(failure([] { integer(json(-1), "n", 0, 49); }), "n: must be between 0 and 49");
    EXPECT_EQ(failure([] { boolean(json(1), "ccw"); }), "ccw: must be true or false, got number");
    EXPECT_EQ(failure([] { text(json(5), "name"); }), "name: must be a string");
    EXPECT_EQ(failure([] { array(json::object(), "base", 3); }), "base: must be an array of 3");
    EXPECT_EQ(failure([] { array(json::array({1, 2}), "base", 3); }), "base: must have 3 entries, has 2");
    EXPECT_EQ(failure([] { point(json::array({1, nullptr}), "p"); }), "p[1]: must be a number, got null");
    EXPECT_EQ(failure([] { member(json::object(), "camera", "matrix"); }), "camera.matrix: missing");
    EXPECT_EQ(failure([] { member(json::object(), "", "crank"); }), "crank: missing");
}

TEST(JsonFields, GoodValuesComeBackTyped) {
    EXPECT_EQ(number(json(-2.5), "x"), -2.5);
    EXPECT_EQ(positive(json(1e-300), "x"), 1e-300);
    EXPECT_EQ(integer(json(49), "id", 0, 49), 49);
    EXPECT_EQ(integer(json(-3), "id", -5, 5), -3);
    EXPECT_TRUE(boolean(json(true), "b"));
    EXPECT_EQ(text(json("pen"), "t"), "pen");
    EXPECT_EQ(point(json::array({3, -4}), "p"), rrr::Vec2(3, -4));
    EXPECT_EQ(member(json{{"k", 2}}, "", "k"), json(2));
}

TEST(JsonFields, KeysAreCheckedAndNamed) {
    EXPECT_EQ(failure([] { onlyKeys(json::array(), "", {"a"}); }), "file: must hold a JSON object");
    EXPECT_EQ(failure([] { onlyKeys(json(3), "view", {"a"}); }), "view: must be a JSON object");
    EXPECT_EQ(failure([] { onlyKeys(json{{"a", 1}, {"b", 2}}, "", {"a"}); }), "b: unknown key");
    EXPECT_EQ(failure([] { onlyKeys(json{{"", 1}}, "path.shape", {"a"}); }), "path.shape.\"\": unknown key");
    EXPECT_EQ(failure([] { onlyKeys(json{{"a", 1}}, "", {"a", "b"}); }), "accepted");
    EXPECT_EQ(child("", "k"), "k");
    EXPECT_EQ(child("a.b", "k"), "a.b.k");
    EXPECT_EQ(item("base", 2), "base[2]");
    EXPECT_EQ(keyField(""), "\"\"");
}

TEST(JsonFields, StrictParsingRefusesRepeatsDepthAndSyntax) {
    EXPECT_EQ(failure([] { parseStrict(R"({"a": {"b": 1, "b": 2}})"); }), "b: given twice");
    EXPECT_EQ(failure([] { parseStrictOrdered(R"({"a": 1, "a": 1})"); }), "a: given twice");
    EXPECT_EQ(failure([] { parseStrict(R"({"": 1, "": 2})"); }), "\"\": given twice");
    // The same key in two objects is no repeat.
    EXPECT_EQ(failure([] { parseStrict(R"({"a": {"k": 1}, "b": {"k": 2}})"); }), "accepted");
    // The document itself is level 0: 32 levels below it are allowed, not 33.
    const std::string deep = std::string(kMaxDepth + 2, '[') + std::string(kMaxDepth + 2, ']');
    EXPECT_EQ(failure([&] { parseStrict(deep); }), "file: nested deeper than 32 levels");
    const std::string deepest = std::string(kMaxDepth + 1, '[') + std::string(kMaxDepth + 1, ']');
    EXPECT_EQ(failure([&] { parseStrict(deepest); }), "accepted");
    const std::string bad = failure([] { parseStrict("{"); });
    EXPECT_EQ(bad.rfind("file: not valid JSON (parse error at line 1", 0), 0u) << bad;
    EXPECT_EQ(bad.find("[json.exception"), std::string::npos) << bad;
    // Member order kept by the ordered reader.
    EXPECT_EQ(parseStrictOrdered(R"({"z": 1, "a": 2})").begin().key(), "z");
}
