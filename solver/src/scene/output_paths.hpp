// Checks on the output path of `triax run` / `triax prepare`, made before the
// run starts (a run may take days): the output and the files written beside
// it must not be an input, and the target directory must be writable.
#pragma once

#include <string>
#include <vector>

namespace triax {

// Every file a run with output `output` may write, with what it is:
// the output, its .tmp, the XDMF (suffix replaced by .xdmf, result files
// only), the checkpoint and the search files.
struct OutputFile {
  std::string path, what;
};
std::vector<OutputFile> output_family(const std::string& output, bool with_xdmf);

// Throws SceneError when `output` is empty or a directory, its directory is
// missing or not writable (a temporary file is created there and removed),
// or any file of its family is one of `inputs` (same path after
// weakly_canonical, or the same file: std::filesystem::equivalent).
// inputs: (path, what) e.g. {scene, "scene file"}; empty paths are skipped.
// SceneError in one short line when `path` is longer than PATH_MAX - 1 or
// has a name longer than NAME_MAX (the system would refuse it, and a message
// would quote it whole). what: e.g. "-o: the output path".
void check_path_length(const std::string& path, const std::string& what);

// Also when any file of the family exists and is not a regular file (a
// directory, FIFO, socket, device or symbolic link): a run creates and
// replaces regular files only.
void check_output_paths(const std::string& output, bool with_xdmf,
                        const std::vector<std::pair<std::string, std::string>>& inputs);

// At write time (something may have appeared since the check): a temporary
// file's path must be absent or a regular file (a stale one is removed), and
// a file about to be replaced by a rename absent or a regular file; else
// SceneError.
void claim_temporary(const std::string& tmp);
void check_replaceable(const std::string& path);

}  // namespace triax

namespace triax {

// Remove the search files of output `output` (.search, .search-best,
// .search-trial and their .tmp): after a failed run they would only replay
// a search that cannot succeed. Nothing happens for an empty output.
void remove_search_files(const std::string& output);

}  // namespace triax
