#include "ChildProcess.h"

#include <QProcess>

#ifdef Q_OS_LINUX
#include <csignal>
#include <sys/prctl.h>
#include <sys/resource.h>
#endif

namespace lucent {

void ChildProcess::prepare(QProcess& process)
{
#ifdef Q_OS_LINUX
    process.setChildProcessModifier([] {
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        ::signal(SIGPIPE, SIG_IGN);
        ::setpriority(PRIO_PROCESS, 0, 5);
    });
#else
    (void)process;
#endif
}

void ChildProcess::stop(QProcess* process, QObject* receiver)
{
    if (!process || process->state() == QProcess::NotRunning)
        return;
    process->disconnect(receiver);
    process->terminate();
    if (!process->waitForFinished(3000)) {
        process->kill();
        process->waitForFinished(3000);
    }
}

} // namespace lucent
