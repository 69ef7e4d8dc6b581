#include "output_paths.hpp"

#include <limits.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "../core/core_types.hpp"

namespace triax {

namespace fs = std::filesystem;

std::vector<OutputFile> output_family(const std::string& output, bool with_xdmf) {
  std::vector<OutputFile> out{{output, "the output"},
                              {output + ".tmp", "the output's temporary file"},
                              {output + ".checkpoint", "the checkpoint"},
                              {output + ".checkpoint.tmp", "the checkpoint's temporary file"},
                              {output + ".search", "the search journal"},
                              {output + ".search.tmp", "the search journal's temporary file"},
                              {output + ".search-best", "the search's best trial"},
                              {output + ".search-best.tmp", "the search's best trial's temporary file"},
                              {output + ".search-trial", "the search's trial in progress"},
                              {output + ".search-trial.tmp", "the search trial's temporary file"}};
  if (with_xdmf) {
    const std::string xdmf = fs::path(output).replace_extension(".xdmf").string();
    out.push_back({xdmf, "the XDMF file (the output with its suffix replaced by .xdmf)"});
    out.push_back({xdmf + ".tmp", "the XDMF's temporary file"});
  }
  return out;
}

namespace {

// What a path that exists is, for a message: "a directory", "a FIFO", ...
const char* kind_of(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    default:
      return "not a regular file";
  }
}

// The type of `path` itself (a link is not followed); not_found when absent.
fs::file_type type_at(const std::string& path) {
  std::error_code ec;
  return fs::symlink_status(path, ec).type();
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec) return true;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

void check_path_length(const std::string& path, const std::string& what) {
  std::size_t longest = 0;
  for (const auto& part : fs::path(path)) longest = std::max(longest, part.string().size());
  if (path.size() < PATH_MAX && longest <= NAME_MAX) return;
  throw SceneError(what + " '" + path.substr(0, 40) + "...' is " + std::to_string(path.size()) +
                   " characters long, with a name of " + std::to_string(longest) + " (at most " +
                   std::to_string(PATH_MAX - 1) + " and " + std::to_string(NAME_MAX) + ")");
}

void check_output_paths(const std::string& output, bool with_xdmf,
                        const std::vector<std::pair<std::string, std::string>>& inputs) {
  if (output.empty()) throw SceneError("-o: the output path is empty");
  // The longest side path (.search-trial.tmp) must fit too.
  check_path_length(output + ".search-trial.tmp", "-o: the output path (with .search-trial.tmp)");
  std::error_code ec;
  if (fs::is_directory(output, ec)) throw SceneError(output + ": -o names a directory; give a file name");
  // A run writes regular files only, and replaces nothing else: a device, a
  // FIFO or a link at any path of its family would be replaced or written
  // through (as root, -o /dev/null replaced /dev/null).
  for (const OutputFile& o : output_family(output, with_xdmf))
    if (const fs::file_type t = type_at(o.path); t != fs::file_type::not_found && t != fs::file_type::regular)
      throw SceneError(o.path + ": " + o.what + " exists and is " + kind_of(t) +
                       "; the run writes and replaces regular files only: choose another -o");
  if (with_xdmf && same_file(fs::path(output).replace_extension(".xdmf").string(), output))
    throw SceneError(output +
                     ": the XDMF file of the snapshots goes beside the result with the suffix replaced by "
                     ".xdmf, so it would replace the result: give -o a name ending in .h5");
  for (const OutputFile& o : output_family(output, with_xdmf))
    for (const auto& [input, what] : inputs)
      if (!input.empty() && same_file(o.path, input))
        throw SceneError(output + ": " + o.what + " (" + o.path + ") is the " + what + " " + input +
                         ", which the run would overwrite; choose another -o");
  const fs::path dir = fs::path(output).has_parent_path() ? fs::path(output).parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw SceneError(output + ": the directory " + dir.string() + " does not exist");
  // Writable? Create and remove a file there (access(2) misjudges ACLs,
  // read-only mounts and root).
  // mkstemp makes a new file of its own name: nothing there is opened or replaced.
  std::string probe = (dir / ".triax-write-test-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) throw SceneError(output + ": cannot write in the directory " + dir.string());
  ::close(fd);
  fs::remove(probe, ec);
}

void claim_temporary(const std::string& tmp) {
  const fs::file_type t = type_at(tmp);
  if (t == fs::file_type::not_found) return;
  if (t != fs::file_type::regular)
    throw SceneError(tmp + ": the temporary file's path is " + std::string(kind_of(t)) + "; nothing was written");
  std::error_code ec;
  fs::remove(tmp, ec);  // a regular one is a stale file of an interrupted write
}

void check_replaceable(const std::string& path) {
  if (const fs::file_type t = type_at(path); t != fs::file_type::not_found && t != fs::file_type::regular)
    throw SceneError(path + ": is " + std::string(kind_of(t)) + ", not a file this run may replace");
}

}  // namespace triax

namespace triax {

void remove_search_files(const std::string& output) {
  if (output.empty()) return;
  std::error_code ignored;
  for (const char* suffix :
       {".search", ".search.tmp", ".search-best", ".search-best.tmp", ".search-trial", ".search-trial.tmp"})
    fs::remove(output + suffix, ignored);
}

}  // namespace triax
