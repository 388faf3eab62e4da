#include "recent_files.h"

#include <QFileInfo>

namespace rrr::studio {

namespace {
QString key(RecentKind kind) {
    return kind == RecentKind::Robot ? QStringLiteral("recent/robots") : QStringLiteral("recent/sessions");
}
}  // namespace

QStringList recentFiles(const QSettings& settings, RecentKind kind) {
    QStringList list = settings.value(key(kind)).toStringList();
    list.removeAll(QString());
    list.removeDuplicates();
    return list.mid(0, kMaxRecent);
}

void addRecentFile(QSettings& settings, RecentKind kind, const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = recentFiles(settings, kind);
    list.removeAll(absolute);
    list.prepend(absolute);
    settings.setValue(key(kind), list.mid(0, kMaxRecent));
}

void removeRecentFile(QSettings& settings, RecentKind kind, const QString& path) {
    QStringList list = recentFiles(settings, kind);
    list.removeAll(QFileInfo(path).absoluteFilePath());
    list.removeAll(path);
    settings.setValue(key(kind), list);
}

}  // namespace rrr::studio
