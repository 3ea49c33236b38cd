// WritePng and the staged files under it: libpng's simplified API, which reports errors by return
// value instead of longjmp (a longjmp across C++ frames would skip destructors), writing into a
// temporary created exclusively beside the target and renamed over it once complete.
#include "png_writer.hpp"

#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "renderer.hpp"

namespace render {
namespace {

std::string Describe(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "a file of an unknown kind";
}

std::string Refuse(const std::string& what) {
  return what + ", not a regular file: refusing to replace it";
}

std::string Directory(const std::string& file) {
  const std::size_t slash = file.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : file.substr(0, slash);
}

// 8 characters of [0-9A-Za-z]: 47 bits from a generator seeded once by the system's entropy, the
// process id and the clock, with a counter, so that processes sharing a directory and threads
// sharing a process do not collide (and when they do, O_EXCL refuses and the next name is tried).
std::string RandomName() {
  static const char kDigits[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz";
  static std::atomic<std::uint64_t> counter{0};
  thread_local std::mt19937_64 generator = [] {
    std::random_device device;
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    std::seed_seq seed{device(), device(), static_cast<unsigned>(getpid()),
                       static_cast<unsigned>(now), static_cast<unsigned>(now >> 32)};
    return std::mt19937_64(seed);
  }();
  std::uint64_t bits = generator() ^ counter.fetch_add(1);
  std::string name;
  for (int i = 0; i < 8; ++i, bits /= 62) name += kDigits[bits % 62];
  return name;
}

}  // namespace

WriteTarget ResolveWriteTarget(const std::string& path) {
  WriteTarget t{path, {}};
  struct stat link {};
  if (path.empty()) {
    t.refusal = "the path is empty";
    return t;
  }
  if (lstat(path.c_str(), &link) != 0) {
    // Nothing there yet (or a directory on the way is missing, which creating the temporary
    // reports): a new file.
    if (errno != ENOENT) t.refusal = std::strerror(errno);
    return t;
  }
  if (S_ISREG(link.st_mode)) return t;
  if (!S_ISLNK(link.st_mode)) {
    t.refusal = Refuse("it is " + Describe(link.st_mode));
    return t;
  }
  // A symbolic link: followed to a regular file, so that the link stays and the file it names is
  // replaced; refused when it leads anywhere else.
  char resolved[PATH_MAX];
  struct stat file {};
  if (realpath(path.c_str(), resolved) == nullptr) {
    t.refusal = errno == ENOENT
                    ? "it is a symbolic link to nothing (dangling): refusing to follow it"
                    : "cannot follow its symbolic link: " + std::string(std::strerror(errno));
    return t;
  }
  if (stat(resolved, &file) != 0) {
    t.refusal = "cannot follow its symbolic link: " + std::string(std::strerror(errno));
    return t;
  }
  if (!S_ISREG(file.st_mode)) {
    t.refusal =
        Refuse("it is a symbolic link to " + std::string(resolved) + ", " + Describe(file.st_mode));
    return t;
  }
  t.file = resolved;
  return t;
}

StagedFile::StagedFile(const std::string& path) : path_(path) {
  const WriteTarget target = ResolveWriteTarget(path);
  if (!target.refusal.empty()) Fail(target.refusal);
  target_ = target.file;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = target_ + "." + RandomName() + ".tmp";
    // O_EXCL: a new file of our own or nothing, never a file (or a link) that was there.
    const int fd = open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
      if (errno == EEXIST) continue;
      Fail("cannot create a temporary file in " + Directory(target_) + ": " + std::strerror(errno));
    }
    temporary_ = name;
    stream_ = fdopen(fd, "wb");
    if (stream_ == nullptr) {
      const int error = errno;
      close(fd);
      Fail(std::string("cannot open a stream on the temporary file: ") + std::strerror(error));
    }
    return;
  }
  Fail("100 temporary names in " + Directory(target_) + " were all taken");
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : path_(std::move(other.path_)),
      target_(std::move(other.target_)),
      temporary_(std::exchange(other.temporary_, {})),
      stream_(std::exchange(other.stream_, nullptr)) {}

StagedFile::~StagedFile() { Discard(); }

void StagedFile::Discard() noexcept {
  if (stream_ != nullptr) std::fclose(std::exchange(stream_, nullptr));
  // Only the file this object created: the name came from an O_EXCL create.
  if (!temporary_.empty()) unlink(std::exchange(temporary_, {}).c_str());
}

void StagedFile::Fail(const std::string& why) {
  Discard();
  throw std::runtime_error("render: cannot write " + path_ + ": " + why);
}

void StagedFile::Close() {
  if (stream_ == nullptr) return;
  std::FILE* stream = std::exchange(stream_, nullptr);
  errno = 0;
  const bool failed = std::fflush(stream) != 0 || std::ferror(stream) != 0;
  const int error = errno;
  if (std::fclose(stream) != 0 || failed) {
    const int reported = failed ? error : errno;
    Fail("writing " + temporary_ + " failed" +
         (reported != 0 ? ": " + std::string(std::strerror(reported)) : std::string()));
  }
}

void StagedFile::Commit() {
  if (temporary_.empty()) Fail("nothing is staged (committed already?)");
  Close();
  // Checked again: the target may have changed while the file was being written.
  struct stat now {};
  if (lstat(target_.c_str(), &now) == 0 && !S_ISREG(now.st_mode))
    Fail(Refuse(target_ + " is now " +
                (S_ISLNK(now.st_mode) ? "a symbolic link" : Describe(now.st_mode))));
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
    Fail("renaming " + temporary_ + " to " + target_ + " failed: " + std::strerror(errno));
  temporary_.clear();
}

namespace {

const std::string& CheckedImage(const Image& image, const std::string& path) {
  const std::size_t expected =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4u;
  if (image.width < 1 || image.height < 1 || image.rgba.size() != expected) {
    throw std::runtime_error("render: cannot write " + path + ": the image is " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             " with " + std::to_string(image.rgba.size()) +
                             " bytes, not 4 per pixel");
  }
  return path;
}

}  // namespace

StagedPng::StagedPng(const Image& image, const std::string& path)
    : file_(CheckedImage(image, path)) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;  // 8-bit, taken as sRGB: libpng writes the sRGB chunk.
  if (!png_image_write_to_stdio(&png, file_.Stream(), 0, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    file_.Fail(why);
  }
  file_.Close();
}

void WritePng(const Image& image, const std::string& path) { StagedPng(image, path).Commit(); }

}  // namespace render
