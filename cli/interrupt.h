// SIGINT and SIGTERM during long commands: the first signal asks the run to
// stop at the next batch boundary (the optimiser's progress callback checks
// InterruptRequested), so that every file can still be written whole with
// status "interrupted"; a second signal exits at once. Files are always
// written atomically, so even that leaves none half-written.
#pragma once

namespace quadtune::cli {

// From the start of every command: a signal exits at once (status 128 +
// signal), removing the output folder's lock first (RemoveOnImmediateExit),
// so that a folder claimed before a command's own handlers are in place, or
// by a command that never polls for an interrupt, is not left locked.
void ExitAtOnceOnInterrupt();
// The handlers of a command that stops at its next batch boundary on the
// first signal (idempotent).
void InstallInterruptHandlers();
bool InterruptRequested();
// 130 after SIGINT, 143 after SIGTERM (128 + signal number); 0 if none.
int InterruptExitCode();
// For tests: forget a previous signal.
void ResetInterrupt();
// A file that the second signal's immediate exit removes before it leaves:
// the output folder's lock (cli/io/output.h), which that exit would
// otherwise leave to block the folder. nullptr: none. `path` must stay valid
// until it is replaced.
void RemoveOnImmediateExit(const char* path);

}  // namespace quadtune::cli
