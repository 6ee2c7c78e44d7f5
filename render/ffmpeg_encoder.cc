#include "render/ffmpeg_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/error.h"

extern char** environ;

namespace sb::render {

namespace {

constexpr std::array<const char*, 10> kPresets = {"ultrafast", "superfast", "veryfast", "faster",
                                                  "fast",      "medium",    "slow",     "slower",
                                                  "veryslow",  "placebo"};

bool IsExecutableFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// A unique empty file "<base>.XXXXXX" (close-on-exec); returns its name, the fd in *fd.
std::string MakeTempFile(const std::string& base, int* fd) {
  std::string name = base + ".XXXXXX";
  *fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (*fd < 0) throw InputError(base + ": cannot create a temporary file: " + std::strerror(errno));
  return name;
}

// Whether an MP4 file is whole: its top-level boxes (32-bit or 64-bit sizes) tile the file
// exactly and include the movie header. ffmpeg can exit 0 after a failed write on a full disk,
// leaving a truncated file; this catches it without another process.
bool Mp4BoxesComplete(const std::string& path, std::string* why) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *why = std::string("cannot read it back: ") + std::strerror(errno);
    return false;
  }
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  uint64_t pos = 0;
  bool has_moov = false;
  while (pos < size) {
    unsigned char header[16];
    if (size - pos < 8 || std::fseek(f, static_cast<long>(pos), SEEK_SET) != 0 ||
        std::fread(header, 1, 8, f) != 8)
      break;
    uint64_t box = (uint64_t{header[0]} << 24) | (uint64_t{header[1]} << 16) |
                   (uint64_t{header[2]} << 8) | header[3];
    if (box == 1) {  // a 64-bit size follows the type
      if (std::fread(header + 8, 1, 8, f) != 8) break;
      box = 0;
      for (int i = 8; i < 16; ++i) box = (box << 8) | header[i];
    }
    if (box < 8 || box > size - pos) break;
    if (std::memcmp(header + 4, "moov", 4) == 0) has_moov = true;
    pos += box;
  }
  std::fclose(f);
  if (pos != size || !has_moov) {
    *why = "the file ffmpeg wrote is incomplete (" + std::to_string(pos) + " of " +
           std::to_string(size) + " bytes in whole boxes" + (has_moov ? "" : ", no movie header") +
           "; a full disk?)";
    return false;
  }
  return true;
}

}  // namespace

void CheckVideoOptions(const VideoOptions& o) {
  auto fail = [&](const std::string& field, const std::string& value, const std::string& problem) {
    throw InputError("video '" + o.path + "' field '" + field + "': value '" + value +
                     "': " + problem);
  };
  if (o.path.empty()) fail("path", "", "must not be empty");
  for (const auto& [field, value] : {std::pair{"width", o.width}, std::pair{"height", o.height}}) {
    if (value < 2 || value > 8192) fail(field, std::to_string(value), "must be in [2, 8192]");
    if (value % 2 != 0) fail(field, std::to_string(value), "must be even for yuv420p");
  }
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) {
    std::ostringstream v;
    v << o.fps;
    fail("fps", v.str(), "must be in (0, 1000]");
  }
  if (o.crf < 0 || o.crf > 51) fail("crf", std::to_string(o.crf), "must be in [0, 51]");
  bool known = false;
  for (const char* p : kPresets) known = known || o.preset == p;
  if (!known) fail("preset", o.preset, "not an x264 preset (ultrafast .. placebo)");
  if (o.ffmpeg.empty()) fail("ffmpeg", "", "must name a program");
}

std::string FindProgram(const std::string& program) {
  if (program.empty()) return "";
  if (program.find('/') != std::string::npos) return IsExecutableFile(program) ? program : "";
  const char* path_env = std::getenv("PATH");
  if (path_env == nullptr) return "";
  std::stringstream dirs(path_env);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (IsExecutableFile(candidate)) return candidate;
  }
  return "";
}

FfmpegEncoder::FfmpegEncoder(const VideoOptions& options) : options_(options) {
  // every check before any work
  CheckVideoOptions(options_);
  const std::string program = FindProgram(options_.ffmpeg);
  if (program.empty()) {
    throw InputError(options_.ffmpeg + " not found on PATH: install the Debian package ffmpeg");
  }
  CheckWritable(options_.path);

  int video_fd = -1, log_fd = -1;
  temp_path_ = MakeTempFile(options_.path + ".tmp", &video_fd);
  ::fchmod(video_fd, 0644);
  ::close(video_fd);
  try {
    log_path_ = MakeTempFile(options_.path + ".log", &log_fd);
  } catch (...) {
    std::remove(temp_path_.c_str());
    throw;
  }

  // a socket, not a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE without raising
  // SIGPIPE, so no process-wide signal disposition is touched
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    ::close(log_fd);
    Cleanup();
    throw InputError("video '" + options_.path + "': socketpair: " + std::strerror(errno));
  }
  socket_fd_ = fds[0];

  std::ostringstream size, fps, crf;
  size << options_.width << "x" << options_.height;
  fps.precision(12);
  fps << options_.fps;
  crf << options_.crf;
  std::vector<std::string> args = {
      program,      "-hide_banner", "-loglevel", "error",   "-y",
      "-f",         "rawvideo",     "-pix_fmt",  "rgb24",   "-video_size",
      size.str(),   "-framerate",   fps.str(),   "-i",      "pipe:0",
      "-an",        "-c:v",         "libx264",   "-preset", options_.preset,
      "-crf",       crf.str(),      "-pix_fmt",  "yuv420p", "-movflags",
      "+faststart", "-f",           "mp4",       temp_path_};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  const int rc = ::posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  ::close(log_fd);
  if (rc != 0) {
    pid_ = -1;
    Cleanup();
    throw InputError("video '" + options_.path + "': cannot start " + program + ": " +
                     std::strerror(rc));
  }
}

FfmpegEncoder::~FfmpegEncoder() {
  if (!finished_) Cleanup();
}

void FfmpegEncoder::Cleanup() {
  if (socket_fd_ >= 0) {
    ::close(socket_fd_);
    socket_fd_ = -1;
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (!temp_path_.empty()) std::remove(temp_path_.c_str());
  if (!log_path_.empty()) std::remove(log_path_.c_str());
}

std::string FfmpegEncoder::LogTail() const {
  std::error_code ec;
  if (log_path_.empty() || !std::filesystem::exists(log_path_, ec)) return "";
  std::string log = ReadFile(log_path_);
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r')) log.pop_back();
  if (log.size() > 2000) log = "..." + log.substr(log.size() - 2000);
  return log;
}

void FfmpegEncoder::Fail(const std::string& what) {
  // stop the child first so its log is complete
  if (socket_fd_ >= 0) {
    ::close(socket_fd_);
    socket_fd_ = -1;
  }
  int status = 0;
  if (pid_ > 0) {
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  const std::string log = LogTail();
  Cleanup();
  finished_ = true;
  throw InputError("video '" + options_.path + "': " + what + (log.empty() ? "" : ": " + log));
}

void FfmpegEncoder::AddFrame(const Image& frame) {
  SB_CHECK(!finished_, "AddFrame after Finish");
  if (frame.width != options_.width || frame.height != options_.height) {
    throw InputError("video '" + options_.path + "': frame is " + std::to_string(frame.width) +
                     "x" + std::to_string(frame.height) + ", expected " +
                     std::to_string(options_.width) + "x" + std::to_string(options_.height));
  }
  // Image rows are top first, which is what rawvideo expects: no flip needed here
  const char* data = reinterpret_cast<const char*>(frame.rgb.data());
  size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t n = ::send(socket_fd_, data, left, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail(std::string("ffmpeg stopped reading frames (") + std::strerror(errno) + ")");
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  ++frames_written_;
}

void FfmpegEncoder::Finish() {
  SB_CHECK(!finished_, "Finish called twice");
  if (frames_written_ == 0) Fail("no frames were added");
  ::shutdown(socket_fd_, SHUT_WR);
  ::close(socket_fd_);
  socket_fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ostringstream why;
    if (WIFEXITED(status)) {
      why << "ffmpeg exited with status " << WEXITSTATUS(status);
    } else {
      why << "ffmpeg killed by signal " << WTERMSIG(status);
    }
    Fail(why.str());
  }
  if (std::string why; !Mp4BoxesComplete(temp_path_, &why)) Fail(why);
  if (std::rename(temp_path_.c_str(), options_.path.c_str()) != 0) {
    Fail(std::string("cannot rename the temporary file into place: ") + std::strerror(errno));
  }
  temp_path_.clear();
  std::remove(log_path_.c_str());
  log_path_.clear();
  finished_ = true;
}

}  // namespace sb::render
