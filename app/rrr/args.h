#pragma once
//! Command-line parsing shared by the `rrr` subcommands. Every error names the argument.

#include "kinematics/robot.h"
#include "kinematics/types.h"

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rrr::cli {

//! Bad command-line input: exit status 2, message on stderr.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! Exit statuses of `rrr`.
enum Exit : int { kOk = 0, kInternal = 1, kBadInput = 2, kNoSolution = 3, kMachineLost = 4 };

//! `--key value` options and `--flag` switches after the subcommand.
class Args {
public:
    //! `flags` are the switches that take no value; every other `--key` takes one.
    //! Throws UsageError for unknown options (not in `known`), missing values, repeats.
    Args(const std::vector<std::string>& argv, const std::vector<std::string>& known,
         const std::vector<std::string>& flags);

    bool has(const std::string& key) const;
    //! Value of a required option; throws UsageError naming it when absent.
    const std::string& required(const std::string& key) const;
    std::optional<std::string> optional(const std::string& key) const;

    //! A comma list of exactly `n` finite numbers, e.g. "0,1000,150".
    std::vector<double> numbers(const std::string& key, std::size_t n) const;
    //! One finite number.
    double number(const std::string& key) const;
    //! `numbers(key, n)`, each of magnitude at most `limit` (named `limitText` in the message).
    std::vector<double> bounded(const std::string& key, std::size_t n, double limit, const char* limitText) const;
    //! --pose X,Y,PHI [robot units, degrees] (or the option `key`): positions within 1e12, φ
    //! within 1e6°; a typed -0 reads as 0 (it is printed back as 0).
    Pose pose(const std::string& key = "pose") const;
    //! A positive integer.
    long integer(const std::string& key) const;

private:
    std::map<std::string, std::string> m_values;
    std::vector<std::string> m_flags;
};

//! `text` in quotes for a message, shortened when it is long, control characters escaped.
std::string quoted(const std::string& text);

//! `text` safe to print on a terminal: control characters (C0, DEL and the C1 range
//! U+0080..U+009F, which can start escape sequences too) are written as \xNN or \u00NN, so
//! a robot name or a typed value cannot move the cursor, recolour or overwrite the output.
//! Newlines are kept when `keepNewlines` (for messages that span lines).
std::string printable(std::string_view text, bool keepNewlines = false);

//! Whether `text` is a working-mode pattern: three characters, each '+' or '-'.
bool isModePattern(std::string_view text);

//! A working mode such as "+-+"; throws UsageError naming --mode.
WorkingMode parseMode(const std::string& text);

//! Angles beyond this many degrees lose their fraction of a turn to rounding.
constexpr double kMaxAngleDeg = 1e6;

//! `v` if its magnitude is at most `limit`; otherwise throws UsageError naming `what`.
double checkMagnitude(double v, double limit, const std::string& what, const char* limitText);

//! Parses a finite double; throws UsageError naming `what`.
double parseNumber(const std::string& text, const std::string& what);
//! Parses a comma list of `n` finite doubles; throws UsageError naming `what`.
std::vector<double> parseNumbers(const std::string& text, std::size_t n, const std::string& what);

//! The robot of --robot (default thesis) seen from its tool point --tool NAME (default P):
//! poses given and printed are then the tool's. Throws RobotError for an unknown tool.
Robot robotOption(const Args& a);

}  // namespace rrr::cli
