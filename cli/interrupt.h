// SIGINT and SIGTERM during long commands: the first signal asks the run to
// stop at the next batch boundary (the optimiser's progress callback checks
// InterruptRequested), so that every file can still be written whole with
// status "interrupted"; a second signal exits at once. Files are always
// written atomically, so even that leaves none half-written.
#pragma once

namespace quadtune::cli {

// Installs the handlers (idempotent).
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
