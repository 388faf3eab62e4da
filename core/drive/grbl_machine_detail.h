#pragma once
//! What the GRBL driver's sources share (GrblMachine's members are split by concern over
//! grbl_machine, grbl_handshake, grbl_answers, grbl_supervision, grbl_run_stream, grbl_estop): limits on a
//! controller's misbehaviour and small text helpers. Internal to the drive.

#include "drive/machine.h"

#include <QByteArray>
#include <QString>

namespace rrr::drive::grbl_detail {

// Consecutive unreadable status reports, or lines of garbage, after which the link is
// not trusted: a real GRBL never sends them.
constexpr int kMaxBadStatus = 3;
constexpr int kMaxGarbageLines = 20;
// "ok"s with no line waiting for them: GRBL never sends one on its own.
constexpr int kMaxUnexpectedOks = 3;
// Longest wait for the feed hold to stop the motors before the E-stop resets anyway [ms].
constexpr int kHoldBeforeReset_ms = 800;

inline QString stepsText(const Steps& s) { return QStringLiteral("%1, %2, %3").arg(s[0]).arg(s[1]).arg(s[2]); }

inline bool isTextLine(const QByteArray& line) {
    // Lines GRBL prints besides answers and reports: [MSG:…], [GC:…], $N=value, >startup.
    return line.startsWith('[') || line.startsWith('$') || line.startsWith('>');
}

}  // namespace rrr::drive::grbl_detail
