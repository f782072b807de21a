// A shader file's bytes as the GL compiler takes them. Students save shaders from every editor:
// Notepad's UTF-8 byte-order mark, a Spanish comment in Latin-1 or Windows-1252 (`// dirección`),
// CRLF or old Mac CR line ends. None of those is a wrong shader, so none may cost a mark: the
// mark is stripped, line ends become LF (lines keep their numbers), and a non-ASCII character in
// a comment becomes '?' (GLSL is ASCII; a comment may say anything). A non-ASCII character in
// code is an error naming its line and column; a file that is really binary, or UTF-16, is
// refused with that reason.
#pragma once

#include <string>

namespace phong {

// Throws phong::Error(name, ...) for UTF-16, binary data, or a non-ASCII character in code.
std::string glslSourceText(const std::string& bytes, const std::string& name);

}  // namespace phong
