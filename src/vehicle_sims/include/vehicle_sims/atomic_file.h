#pragma once
/**
 * @file atomic_file.h
 * @brief Result files that are never left half-written: every tool writes its CSVs to
 *        `PATH.part` and renames them into place only when the whole file was written.
 *        A run that fails or is killed leaves the previous file (or none), not a partial one.
 */
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace vehicle_sims {

/** An output file written through `PATH.part`; commit() renames it to PATH. Destroyed
 *  uncommitted (an exception on the way), it removes the temporary file. */
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path)
      : path_(std::move(path)), tmp_(path_.string() + ".part"), out_(tmp_, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }

  /** The stream to write the file's content to. */
  std::ostream& os() { return out_; }

  /** Flushes and renames the file into place; throws naming the file when either fails. */
  void commit() {
    out_.close();
    if (!out_) throw std::runtime_error("write failed: " + tmp_.string());
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);
    if (ec) throw std::runtime_error("cannot write " + path_.string() + ": " + ec.message());
    committed_ = true;
  }

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/** Writes `text` to `path` through an AtomicFile. */
inline void writeFileAtomic(const std::filesystem::path& path, const std::string& text) {
  AtomicFile f(path);
  f.os() << text;
  f.commit();
}

}  // namespace vehicle_sims
