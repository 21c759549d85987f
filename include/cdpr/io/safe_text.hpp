/// @file
/// Input text made safe to print: every message that quotes a file's or the command line's text
/// goes through excerpt() (or escape_text()), so control characters, terminal escape sequences
/// and bytes that are not UTF-8 never reach a terminal raw, and a binary file does not flood it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace cdpr::io {

/// Longest excerpt of input text a message quotes [characters].
inline constexpr std::size_t kExcerptLength = 60;

/// The text with everything that could act on a terminal escaped: tab, newline and CR as \t,
/// \n, \r; other C0 controls, DEL and bytes that are not valid UTF-8 as \xNN; C1 controls and
/// bidirectional overrides as \u{NNNN}. Printable UTF-8 (and the backslash) is kept.
[[nodiscard]] std::string escape_text(std::string_view text);

/// At most max_chars characters (code points) of text, escaped as escape_text(); a cut text
/// ends with "..." and the number of bytes left off.
[[nodiscard]] std::string excerpt(std::string_view text, std::size_t max_chars = kExcerptLength);

/// text for the inside of an HTML <script> block: every "</" written as "<\/", so that nothing in
/// it ends the block early (in a JSON string "\/" is "/").
[[nodiscard]] std::string escape_script_text(std::string_view text);

/// True if text holds a character escape_text() would escape other than tab, newline and CR
/// (a control character, a bidirectional override or a byte that is not UTF-8).
[[nodiscard]] bool has_control_characters(std::string_view text);

/// Byte offset of the first byte that makes text not UTF-8 text (a NUL, or an invalid UTF-8
/// sequence), or std::string_view::npos.
[[nodiscard]] std::size_t find_binary(std::string_view text);

/// text with &, <, > and " replaced by their HTML entities, safe inside an element or a quoted
/// attribute of the HTML reports.
[[nodiscard]] std::string html_escape(std::string_view text);

/// text without a leading UTF-8 byte-order mark (EF BB BF), as Excel writes CSV files.
[[nodiscard]] std::string_view strip_bom(std::string_view text);

}  // namespace cdpr::io
