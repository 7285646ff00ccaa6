#pragma once
// The most recently opened or saved scenes, kept in QSettings, shown in File > Open Recent.

#include <QObject>
#include <QStringList>

class QMenu;

namespace lucent {

class RecentFiles : public QObject
{
    Q_OBJECT
public:
    static constexpr int kMaximum = 8;

    /// Fills `menu` each time it is about to show.
    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

    QStringList files() const;
    /// Moves `path` to the top (adds it when new).
    void add(const QString& path);
    void remove(const QString& path);
    void clear();

signals:
    void openRequested(const QString& path);

private:
    void store(const QStringList& files);
    void populate();

    QMenu* m_menu;
};

} // namespace lucent
