#include "lib/io/output_file.hpp"

#include <stdlib.h>  // mkdtemp (POSIX)

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <system_error>

#include "lib/core/errors.hpp"

namespace caliber {
namespace {

std::string reason(int error) {
  return error != 0 ? std::string(std::strerror(error)) : std::string("unknown error");
}

}  // namespace

OutputFile::OutputFile(std::filesystem::path path, Mode mode) : path_(std::move(path)) {
  errno = 0;
  file_ = std::fopen(path_.c_str(), mode == Mode::append ? "ab" : "wb");
  if (!file_) fail("cannot create the file", errno);
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

void OutputFile::fail(const char* action, int error) {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  throw OutputError(path_.string() + ": " + action + ": " + reason(error));
}

void OutputFile::write(std::string_view text) {
  if (!file_) throw OutputError(path_.string() + ": cannot write: the file is closed");
  if (text.empty()) return;
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("cannot write", errno);
}

void OutputFile::flush() {
  if (!file_) throw OutputError(path_.string() + ": cannot write: the file is closed");
  errno = 0;
  if (std::fflush(file_) != 0) fail("cannot write", errno);
}

void OutputFile::close() {
  if (!file_) return;
  flush();
  std::FILE* f = file_;
  file_ = nullptr;
  errno = 0;
  if (std::fclose(f) != 0) {
    const int error = errno;
    throw OutputError(path_.string() + ": cannot write: " + reason(error));
  }
}

void make_output_dir(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw OutputError(dir.string() + ": cannot create the output directory: " + ec.message());
  }
  if (!std::filesystem::is_directory(dir, ec)) {
    throw OutputError(dir.string() +
                      ": cannot create the output directory: a file of that name "
                      "is in the way");
  }
}

TemporaryFolder::TemporaryFolder(std::string_view prefix) {
  std::error_code ec;
  std::filesystem::path root = std::filesystem::temp_directory_path(ec);
  if (ec) throw OutputError("the temporary directory (TMPDIR): " + ec.message());
  std::string name = (root / (std::string(prefix) + "-XXXXXX")).string();
  errno = 0;
  if (mkdtemp(name.data()) == nullptr) {
    const int error = errno;
    throw OutputError(name + ": cannot create a temporary folder: " + reason(error));
  }
  path_ = name;
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_text_file(const std::filesystem::path& file, std::string_view text) {
  if (file.has_parent_path()) make_output_dir(file.parent_path());
  try {
    OutputFile out(file);
    out.write(text);
    out.close();
  } catch (const OutputError&) {
    // No truncated file is left to be taken for a result; only a regular file is removed
    // (never a device such as /dev/full, a pipe, or what a symbolic link points to).
    std::error_code ec;
    if (std::filesystem::symlink_status(file, ec).type() == std::filesystem::file_type::regular) {
      std::filesystem::remove(file, ec);
    }
    throw;
  }
}

void flush_stdout() {
  errno = 0;
  std::cout.flush();
  const bool cout_ok = static_cast<bool>(std::cout);
  int error = errno;
  if (cout_ok && std::fflush(stdout) == 0 && !std::ferror(stdout)) return;
  if (error == 0) error = errno;
  std::cout.clear();
  std::clearerr(stdout);
  throw OutputError("standard output: cannot write: " + reason(error));
}

void write_stdout(std::string_view text) {
  flush_stdout();  // what went to std::cout before goes first
  errno = 0;
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) {
    const int error = errno;
    std::clearerr(stdout);
    throw OutputError("standard output: cannot write: " + reason(error));
  }
  flush_stdout();
}

}  // namespace caliber
