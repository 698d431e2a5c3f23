#include "gnuplot.hpp"

#include "usage_error.hpp"

#include <fstream>
#include <iterator>
#include <sys/wait.h>
#include <unistd.h>

namespace brio::app {
namespace {

// runs gnuplot on a script file, without a shell; its exit status
int run_gnuplot(const std::string& script) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const char* argv[] = {"gnuplot", script.c_str(), nullptr};
    ::execvp("gnuplot", const_cast<char* const*>(argv));
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// whether the file is a whole PNG: the signature first and the IEND chunk last (gnuplot exits 0 when a full disk
// leaves its picture empty or cut short)
bool whole_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() >= signature.size() + iend.size() && bytes.compare(0, signature.size(), signature) == 0 &&
         bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
}

}  // namespace

void require_gnuplot_text(const std::string& what, const std::string& text) {
  for (std::size_t k = 0; k < text.size(); ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c < 0x20 || c == 0x7f) {
      throw UsageError(what + ": holds a control character (code " + std::to_string(c) + ") at position " +
                       std::to_string(k + 1) + "; the text drawn by gnuplot must be printable");
    }
  }
}

std::string gnuplot_single_quoted(const std::string& s) {
  require_gnuplot_text("text for gnuplot", s);
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void finish_gnuplot_png(const std::filesystem::path& dir, const std::filesystem::path& temp_png,
                        const std::string& path, const std::string& option) {
  const int rc = run_gnuplot((dir / "plot.gp").string());
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  if (rc != 0 || !std::filesystem::exists(temp_png)) {
    std::filesystem::remove(temp_png, ec);
    throw UsageError(option + ": gnuplot failed (is the Debian package gnuplot-nox installed?)");
  }
  if (!whole_png(temp_png)) {
    std::filesystem::remove(temp_png, ec);
    throw UsageError(path + ": gnuplot could not write the whole picture (is the disk full?); nothing was replaced");
  }
  std::filesystem::rename(temp_png, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(temp_png, ec);
    throw UsageError(path + ": cannot replace the file: " + why);
  }
}

}  // namespace brio::app
