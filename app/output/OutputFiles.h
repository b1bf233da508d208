// app output files: the output folder, the run's file pair and single files, written so that a
// shared output folder, a concurrent run or a failed write can neither redirect nor corrupt them
// (README "Output files"):
//
//   - Every file is first written to a new temporary file in the target's folder with a unique
//     name, TARGET.XXXXXXXX.tmp (8 random hex digits), created with O_CREAT | O_EXCL | O_NOFOLLOW
//     and mode 0644 minus the umask: an existing file or symbolic link of any name, e.g. a link
//     planted at DIR/mass.csv.tmp, is never opened, followed or truncated.
//   - The temporary is written completely, fsync'ed and closed, then renamed over the target
//     (rename replaces a link at the target itself, never what it points to), and the folder
//     is fsync'ed, so after a crash the target is the old or the new file, never a mix.
//   - A run's pair NAME.csv / NAME.json: both temporaries are written completely first; then,
//     under an exclusive flock(2) of the output folder, both are renamed in place. Concurrent
//     lpctl runs with the same --out and --name therefore replace the pair one run at a time:
//     afterwards DIR holds one run's complete CSV and the JSON of the same run (its sample count
//     = the CSV's rows), whatever the interleaving; the last run to rename wins. (A reader that
//     takes no lock may see the old JSON beside the new CSV for the microseconds between the
//     two renames.)
//   - On any failure (a write error, an exception of the writer, a target that is a folder) the
//     temporaries are removed and the files that were there before stay as they were; if the
//     second rename of the pair fails, the first target is restored from a hard link taken
//     under the lock before the renames.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

#include "app/run/Recorder.h"

namespace app {

// File names (one path component) may have at most this many bytes (Linux NAME_MAX).
inline constexpr std::size_t kMaxFileNameBytes = 255;
// What a temporary adds to its target's file name: ".XXXXXXXX.tmp".
inline constexpr std::size_t kTemporarySuffixBytes = 13;
// The longest output base name NAME: NAME.json plus the temporary suffix must fit in
// kMaxFileNameBytes (255 - 5 - 13 = 237 bytes).
inline constexpr std::size_t kMaxOutputNameBytes = kMaxFileNameBytes - 5 - kTemporarySuffixBytes;

// DIR/NAME.csv and DIR/NAME.json.
std::string csvPathOf(const std::string& dir, const std::string& name);
std::string jsonPathOf(const std::string& dir, const std::string& name);

// Whether paths a and b name the same file, whether or not it exists yet ("out/./a.csv" is
// "out/a.csv"; symbolic links resolved): an output that would be written over an input the same
// command reads (plot's --out over its CSV, compare's files over a RUN.csv) is refused with it.
bool isSameFile(const std::string& a, const std::string& b);

// Creates the output folder if needed and checks that a file can be created in it (a temporary
// made as above and removed again). Throws std::invalid_argument naming --out and the reason
// otherwise. Creates no file that outlives the call.
void prepareOutputFolder(const std::string& dir);

// Writes `path` through a temporary and renames it into place (single files: the plot, the
// runtime study's CSV). On failure removes the temporary, keeps any earlier `path` and throws
// std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

// Writes the CSV of `record` for csvPath, then the JSON summary (writeJson, which is told how
// long the CSV took, s) for jsonPath, and renames both into place as one pair (see above). On
// any failure nothing of this run remains, the earlier pair stays, and std::runtime_error names
// the file.
void writeRunFiles(const std::string& csvPath, const std::string& jsonPath, const Recorder& record,
                   const std::function<void(std::ostream&, double csvWriteSeconds)>& writeJson);

}  // namespace app
