#pragma once
// drawing PNGs with gnuplot without a shell: quoting for its scripts, running it, moving the picture into place

#include <filesystem>
#include <string>

namespace brio::app {

// a gnuplot single-quoted string literal (quotes doubled)
std::string gnuplot_single_quoted(const std::string& s);
// a gnuplot double-quoted string literal (quotes and backslashes escaped)
std::string gnuplot_double_quoted(const std::string& s);
// runs gnuplot on dir/plot.gp (which writes temp_png), removes dir, and renames temp_png to path; throws UsageError
// naming option when gnuplot fails or the rename does
void finish_gnuplot_png(const std::filesystem::path& dir, const std::filesystem::path& temp_png,
                        const std::string& path, const std::string& option);

}  // namespace brio::app
