#pragma once
// drawing PNGs with gnuplot without a shell: user text passed so that it cannot become a command, running it,
// moving the picture into place

#include <filesystem>
#include <string>

namespace brio::app {

// throws UsageError naming what unless text can stand in a gnuplot script as a single-quoted string: no control
// characters (a newline would end the string and start a command of the user's); called before any work
void require_gnuplot_text(const std::string& what, const std::string& text);
// a gnuplot single-quoted string literal (quotes doubled; no backquote or macro substitution happens inside one);
// throws UsageError on a control character, as require_gnuplot_text
std::string gnuplot_single_quoted(const std::string& s);
// runs gnuplot on dir/plot.gp (which writes temp_png), removes dir, and renames temp_png to path; throws UsageError
// naming option when gnuplot fails or the rename does
void finish_gnuplot_png(const std::filesystem::path& dir, const std::filesystem::path& temp_png,
                        const std::string& path, const std::string& option);

}  // namespace brio::app
