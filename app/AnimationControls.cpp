#include "AnimationControls.h"

#include <QAction>
#include <QActionGroup>
#include <QLocale>
#include <QMenu>

#include <cmath>

namespace lucent {

AnimationControls::AnimationControls(Document* document, QMenu* menu, QObject* parent)
    : QObject(parent), m_document(document), m_menu(menu)
{
    m_play = new QAction(tr("&Play"), this);
    m_play->setObjectName(QStringLiteral("actionPlayPause"));
    m_play->setShortcut(QKeySequence(Qt::Key_P));
    m_play->setStatusTip(tr("Play or pause the selected animation"));
    connect(m_play, &QAction::triggered, this, &AnimationControls::togglePlay);

    m_rewind = new QAction(tr("Re&wind"), this);
    m_rewind->setObjectName(QStringLiteral("actionRewind"));
    m_rewind->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_P));
    m_rewind->setStatusTip(tr("Go back to the start of the animation"));
    connect(m_rewind, &QAction::triggered, this, &AnimationControls::rewind);

    m_timer.setInterval(kTickMs);
    connect(&m_timer, &QTimer::timeout, this, &AnimationControls::tick);
    connect(m_document, &Document::sceneReset, this, &AnimationControls::rebuildMenu);
    connect(m_document, &Document::animationsChanged, this, &AnimationControls::rebuildMenu);
    connect(m_document, &Document::changed, this, &AnimationControls::onDocumentChanged);
    rebuildMenu();
}

QString AnimationControls::clipName(int index) const
{
    const auto& clips = m_document->scene().animations;
    if (index < 0 || index >= int(clips.size()))
        return tr("No animation");
    const std::string& name = clips[std::size_t(index)].name;
    return name.empty() ? tr("Animation %1").arg(index) : QString::fromStdString(name);
}

QString AnimationControls::statusText() const
{
    const int index = m_document->animation();
    if (index < 0)
        return {};
    const QLocale locale;
    const double duration = m_document->scene().animations[std::size_t(index)].duration();
    return tr("%1  t = %2 / %3 s")
        .arg(clipName(index), locale.toString(m_document->animationTime(), 'f', 2),
             locale.toString(duration, 'f', 2));
}

void AnimationControls::rebuildMenu()
{
    // A new scene starts still: its clips are not the old ones (reset() chose none).
    m_timer.stop();
    m_menu->clear(); // Play and Rewind are ours and survive; the old clip entries go below
    delete m_clips;
    m_clips = new QActionGroup(this);
    m_clips->setExclusive(true);
    const int count = int(m_document->scene().animations.size());
    for (int index = -1; index < count; ++index) {
        QAction* entry = m_clips->addAction(clipName(index));
        entry->setObjectName(index < 0 ? QStringLiteral("actionNoAnimation")
                                       : QStringLiteral("actionAnimation%1").arg(index));
        entry->setCheckable(true);
        entry->setData(index);
        connect(entry, &QAction::triggered, this,
                [this, index] { m_document->setAnimation(index); });
        m_menu->addAction(entry);
        if (index < 0 && count > 0)
            m_menu->addSeparator();
    }
    m_menu->addSeparator();
    m_menu->addAction(m_play);
    m_menu->addAction(m_rewind);
    if (!m_extraActions.empty())
        m_menu->addSeparator();
    for (QAction* a : m_extraActions)
        m_menu->addAction(a);
    updateActions();
}

void AnimationControls::addMenuAction(QAction* action)
{
    m_extraActions.push_back(action);
    rebuildMenu();
}

void AnimationControls::onDocumentChanged(ChangeFlags what)
{
    // Edits change neither the clip nor the clock; a reset comes with ChangeAll.
    if (what & ChangePose)
        updateActions();
}

void AnimationControls::updateActions()
{
    const int active = m_document->animation();
    for (QAction* entry : m_clips->actions())
        entry->setChecked(entry->data().toInt() == active);
    if (active < 0)
        m_timer.stop();
    m_play->setEnabled(active >= 0);
    m_rewind->setEnabled(active >= 0);
    m_play->setText(isPlaying() ? tr("&Pause") : tr("&Play"));
    emit statusTextChanged(statusText());
}

void AnimationControls::play()
{
    if (m_document->animation() < 0 || isPlaying())
        return;
    m_clock.start();
    m_timer.start();
    updateActions();
}

void AnimationControls::pause()
{
    if (!isPlaying())
        return;
    m_timer.stop();
    updateActions();
}

void AnimationControls::togglePlay()
{
    if (isPlaying())
        pause();
    else
        play();
}

void AnimationControls::rewind()
{
    m_document->setAnimationTime(0.0);
    m_clock.restart(); // the next tick counts from here
}

void AnimationControls::tick()
{
    const int index = m_document->animation();
    if (index < 0) {
        pause();
        return;
    }
    const double elapsed = double(m_clock.nsecsElapsed()) * 1e-9;
    m_clock.restart();
    const double duration = m_document->scene().animations[std::size_t(index)].duration();
    // Loop: past the end continues from the start; a clip without length stays at 0.
    const double t =
        duration > 0.0 ? std::fmod(m_document->animationTime() + elapsed, duration) : 0.0;
    m_document->setAnimationTime(t);
}

} // namespace lucent
