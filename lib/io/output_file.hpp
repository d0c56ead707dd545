#pragma once
// Writing outputs with every write checked, files and the standard output alike: a full disk,
// a file-size limit or a missing permission stops the command with OutputError naming the
// file and the system's reason, so that no run claims a file it did not write.
#include <cstdio>
#include <filesystem>
#include <string_view>

namespace caliber {

/// A file being written. Every write, every flush and the close are checked.
class OutputFile {
 public:
  enum class Mode {
    truncate,  ///< a new file (an existing one is emptied)
    append,    ///< added to the end of an existing file (created when missing)
  };
  /// Opens the file; its directory must exist. Throws OutputError.
  explicit OutputFile(std::filesystem::path path, Mode mode = Mode::truncate);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Closes a file that close() was not called on, without checking (unwinding paths only:
  /// call close() to know that the data reached the file).
  ~OutputFile();

  /// Throws OutputError when the text cannot be written.
  void write(std::string_view text);
  /// Hands the buffered text to the system; throws OutputError when it refuses it.
  void flush();
  /// Flushes and closes; throws OutputError when the data did not reach the file.
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void fail(const char* action, int error);
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

/// Creates an output directory and its parents; throws OutputError when it cannot.
void make_output_dir(const std::filesystem::path& dir);

/// A folder of its own under the system's temporary directory (TMPDIR or /tmp) for files a
/// computation streams and reads back, removed with everything in it when the object goes.
class TemporaryFolder {
 public:
  /// Creates it (mkdtemp: a new name, readable by this user only); throws OutputError.
  explicit TemporaryFolder(std::string_view prefix = "caliber");
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  ~TemporaryFolder();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Writes a whole file (creating its directory). On failure a partial regular file is removed
/// and OutputError names the file.
void write_text_file(const std::filesystem::path& file, std::string_view text);

/// Writes to the standard output and flushes it; throws OutputError ("standard output: ...")
/// when the text does not get out (stdout on a full device, a closed pipe).
void write_stdout(std::string_view text);

/// Flushes everything written to std::cout and stdout; throws OutputError when it fails.
void flush_stdout();

}  // namespace caliber
