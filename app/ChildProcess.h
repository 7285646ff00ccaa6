#pragma once
// What the editor's background jobs (VideoExportJob, QualityBenchJob) do alike with the `lucent`
// child they run: start it so that it cannot outlive the editor or slow it, and stop it when the
// job goes away.

class QObject;
class QProcess;

namespace lucent {

struct ChildProcess
{
    /// Before start(): on Linux the child gets SIGTERM should the editor die without stopping it
    /// (so it cleans up instead of working on for nobody), ignores SIGPIPE (its progress then
    /// goes into a pipe nobody reads, and SIGPIPE would kill it before it could clean up), and
    /// runs at nice 5, a little below the editor, so that editing stays smooth.
    static void prepare(QProcess& process);
    /// The job is going away: a running child is disconnected from `receiver`, sent SIGTERM and,
    /// if it has not ended within 3 s, killed; waits for it either way.
    static void stop(QProcess* process, QObject* receiver);
};

} // namespace lucent
