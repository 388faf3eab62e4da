#pragma once
//! The recently used robot files and sessions, newest first, kept in the settings.

#include <QSettings>
#include <QStringList>

namespace rrr::studio {

enum class RecentKind { Robot, Session };

//! The remembered files of a kind, newest first (at most kMaxRecent).
QStringList recentFiles(const QSettings& settings, RecentKind kind);
//! Puts `path` (made absolute) first in its list.
void addRecentFile(QSettings& settings, RecentKind kind, const QString& path);
//! Drops `path` from its list (it could not be opened).
void removeRecentFile(QSettings& settings, RecentKind kind, const QString& path);

inline constexpr int kMaxRecent = 8;

}  // namespace rrr::studio
