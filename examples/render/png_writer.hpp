#pragma once
/// \file
/// Files written whole or not at all, beside the file they replace: a new temporary is created
/// exclusively (O_CREAT | O_EXCL, a fresh random name) in the target's directory, written and
/// closed, and only then renamed over the target. Nothing that was there before is opened,
/// truncated or deleted on the way; a failure removes only the temporary this process created.
///
/// What may be replaced: nothing yet, or a regular file. A symbolic link is followed when it
/// names an existing regular file: that file is replaced and the link keeps pointing at it.
/// Anything else at the path is refused before anything is written: a directory, a device
/// (`-o /dev/full` run as root once replaced the device node), a FIFO, a socket, a link to one
/// of those, a dangling link or a link loop. The target is checked again right
/// before the rename; a directory that others can write to can still swap it in between, which
/// no rename-based writer prevents. There is no fsync: a crash may lose the newest file, never
/// leave a torn one in its place.

#include <cstdio>
#include <string>

#include "renderer.hpp"

namespace render {

/// Where a file written to `path` is put, or why it cannot be.
struct WriteTarget {
  std::string file;     ///< What the rename replaces: path, or the file a link at path names.
  std::string refusal;  ///< Empty when the file can be written; else why not ("it is a FIFO...").
};

/// Classifies what is at path without opening it (lstat, stat, realpath only).
WriteTarget ResolveWriteTarget(const std::string& path);

/// A temporary file beside a target, put in place by Commit() and otherwise removed again.
/// Errors throw std::runtime_error("render: cannot write <path>: <why>").
class StagedFile {
 public:
  /// Refuses a path ResolveWriteTarget refuses; creates <target>.<random>.tmp, mode 0666 less
  /// the umask, in the target's directory, and opens it for writing.
  explicit StagedFile(const std::string& path);
  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&&) = delete;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  /// Removes the temporary unless it was committed.
  ~StagedFile();

  const std::string& Path() const { return path_; }            ///< The path as given.
  const std::string& Temporary() const { return temporary_; }  ///< Empty once committed.
  /// The open stream; null after Close().
  std::FILE* Stream() const { return stream_; }
  /// Flushes and closes the stream; a write that failed (a full disk, a file size limit) throws
  /// here, after removing the temporary.
  void Close();
  /// Closes, checks the target again, and renames the temporary over it. On failure the target
  /// is as it was and the temporary is removed.
  void Commit();
  /// Removes the temporary and throws std::runtime_error("render: cannot write <path>: <why>").
  [[noreturn]] void Fail(const std::string& why);

 private:
  void Discard() noexcept;

  std::string path_, target_, temporary_;
  std::FILE* stream_ = nullptr;
};

/// image as an 8-bit RGBA PNG tagged sRGB, written completely into a StagedFile at
/// construction; Commit() puts it in place. A sequence stages every frame, then commits them all,
/// so that a failure while rendering leaves every file that was there before as it was.
class StagedPng {
 public:
  /// Throws std::runtime_error naming the path for an inconsistent image, a refused target or
  /// any write error, leaving nothing behind.
  StagedPng(const Image& image, const std::string& path);
  void Commit() { file_.Commit(); }
  const std::string& Path() const { return file_.Path(); }

 private:
  StagedFile file_;
};

}  // namespace render
