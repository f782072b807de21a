// Text from files, made safe to put in a one-line message or in markup (HTML, XML).
#pragma once

#include <string>
#include <string_view>

namespace phong {

// At most 80 characters of `text`, control characters (a newline, say) shown as '?', in quotes
// when `quoted`: a message built from a file's content stays one line whatever the file holds.
std::string printable(std::string_view text, bool quoted = true);

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
// U+10FFFF): what a JSON document may hold. Command-line text is checked before it reaches one.
bool validUtf8(std::string_view text);

// What a message says without its particulars: digit runs as '#', quoted and parenthesised
// parts as "(…)". Two warnings of one kind have one shape ("lights[3] (Lamp): intensity 0" and
// "lights[12] (Sun): intensity 0").
std::string messageShape(std::string_view text);

// `name` as one segment of a relative URL: letters, digits and - _ . ~ as they are, every other
// byte %XX (any file stem is a valid case or student name).
std::string urlPathSegment(std::string_view name);

// `text` as XML or HTML character data or a quoted attribute value: & < > " ' as entities.
std::string markupEscaped(std::string_view text);

// `text` for a terminal, whole: control characters (ESC, CR, a newline, DEL, C1) and bytes that
// are not UTF-8 shown escaped as \x1b, \xe9; a backslash as \\. A name a student chose cannot
// move the cursor, erase a line or colour the rest of the output.
std::string terminalSafe(std::string_view text);
// The same for a message of several lines (a driver's log under a file name): its newlines and
// tabs kept, everything else as terminalSafe shows it. Every error this program prints.
std::string terminalSafeLines(std::string_view text);

// `text` as well-formed UTF-8: each byte that is not, U+FFFD (an HTML page whatever a file
// name's bytes).
std::string utf8Repaired(std::string_view text);

// How many columns `text` takes on a terminal: its UTF-8 code points (combining and wide
// characters apart), so that a table of names lines up whatever their bytes.
std::size_t displayWidth(std::string_view text);

}  // namespace phong
