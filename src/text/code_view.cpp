#include "text/code_view.h"

#include <algorithm>
#include <string>

#include "text/burned_text.h"

namespace phong {
namespace {

void fill(ImageRGBA8& image, int x0, int y0, int x1, int y1, const unsigned char rgb[3]) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = rgb[k];
    }
  }
}

std::string untabbed(const std::string& line) {
  std::string out;
  for (char c : line) out += c == '\t' ? std::string("  ") : std::string(1, c);
  return out;
}

// The lines shown of an excerpt, at most `rows`: all, or a window around the highlighted ones
// (-1 marks an elided run, drawn "…").
std::vector<int> shownLines(const CodeExcerpt& excerpt, int rows) {
  const int count = int(excerpt.lines.size());
  std::vector<int> out;
  if (count <= rows) {
    for (int i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  int first = 0, last = count - 1;  // the highlighted span, or the start
  const auto marked = std::find(excerpt.highlighted.begin(), excerpt.highlighted.end(), true);
  if (marked != excerpt.highlighted.end()) {
    first = int(marked - excerpt.highlighted.begin());
    last = count - 1 -
           int(std::find(excerpt.highlighted.rbegin(), excerpt.highlighted.rend(), true) -
               excerpt.highlighted.rbegin());
  } else {
    last = 0;
  }
  const int room = std::max(1, rows - 2);  // an elision mark above and below at most
  int begin = std::max(0, std::min(first - (room - (last - first + 1)) / 2, count - room));
  const int end = std::min(count, begin + room);
  if (begin > 0) out.push_back(-1);
  for (int i = begin; i < end; ++i) out.push_back(i);
  if (end < count) out.push_back(-1);
  return out;
}

std::size_t codepointCount(const std::string& text) {
  std::size_t count = 0;
  for (unsigned char c : text) count += (c & 0xC0) != 0x80 ? 1 : 0;
  return count;
}

std::string firstCodepoints(const std::string& text, std::size_t count) {
  std::size_t at = 0, seen = 0;
  while (at < text.size()) {
    if ((static_cast<unsigned char>(text[at]) & 0xC0) != 0x80 && seen++ == count) break;
    ++at;
  }
  return text.substr(0, at);
}

std::string dropCodepoints(const std::string& text, std::size_t count) {
  return text.substr(firstCodepoints(text, count).size());
}

}  // namespace

int codeColumnWidth(int slide_width) { return slide_width * 9 / 25; }  // 36 %

void burnCode(ImageRGBA8& image, int x, int y, int width, int height,
              const std::vector<CodeExcerpt>& excerpts) {
  const unsigned char ground[3] = {22, 22, 28}, band[3] = {92, 70, 16};
  fill(image, x, y, x + width, y + height, ground);
  if (excerpts.empty() || width < 40 || height < 40) return;
  // The size: a line at most a 30th of the slide's height (the caption's), the longest line
  // within the column where that leaves it readable, never under a 60th (18 px at 1080p, what
  // the back of a room still reads): longer lines are then cut at the column's edge with "…".
  std::size_t longest = 0;
  int rows = 0;
  for (const CodeExcerpt& excerpt : excerpts) {
    rows += 2 + int(excerpt.lines.size());  // title, lines, a gap
    for (std::size_t i = 0; i < excerpt.lines.size(); ++i) {
      const std::string numbered =
          std::to_string(excerpt.first_line + int(i)) + "  " + untabbed(excerpt.lines[i]);
      longest = std::max(longest, numbered.size());
    }
  }
  const int margin = std::max(4, width / 40);
  TextStyle code;
  code.mono = true;
  code.backing = false;
  const int largest = std::max(10, image.height / 30), smallest = std::max(10, image.height / 60);
  // DejaVu Sans Mono advances 0.6 em.
  const int fit =
      int(float(width - 2 * margin) / (0.602f * float(std::max<std::size_t>(longest, 1))));
  code.size_px = std::clamp(fit, smallest, largest);
  const std::size_t columns =
      std::size_t(float(width - 2 * margin) / (0.602f * float(code.size_px)));
  TextStyle title = code;
  title.mono = false;
  title.red = 255, title.green = 220, title.blue = 120;
  const int line_height = code.size_px + code.size_px / 6;
  const int room_rows = (height - 2 * margin) / line_height;
  // Rows each excerpt may take when all do not fit: the room shared out evenly.
  const int share = std::max(3, room_rows / int(excerpts.size()) - 2);
  int pen = y + margin;
  for (const CodeExcerpt& excerpt : excerpts) {
    if (pen + line_height > y + height) break;
    burnText(image, x + margin, pen, excerpt.title, title);
    pen += line_height + code.size_px / 3;
    const int number_width =
        int(std::to_string(excerpt.first_line + int(excerpt.lines.size())).size());
    for (int i : shownLines(excerpt, rows <= room_rows ? int(excerpt.lines.size()) : share)) {
      if (pen + line_height > y + height - margin / 2) break;
      TextStyle style = code;
      std::vector<std::string> rows_of_line = {"  …"};
      const bool marked = i >= 0 && excerpt.highlighted[std::size_t(i)];
      if (i >= 0) {
        std::string number = std::to_string(excerpt.first_line + i);
        number.insert(0, std::size_t(std::max(0, number_width - int(number.size()))), ' ');
        rows_of_line = {number + "  " + untabbed(excerpt.lines[std::size_t(i)])};
        if (!marked) style.red = style.green = style.blue = 190;
        if (codepointCount(rows_of_line[0]) > columns) {
          // A line the step is about is wrapped, whole; any other is cut at the edge.
          const std::string whole = rows_of_line[0];
          rows_of_line = {firstCodepoints(whole, columns - 1) + (marked ? "" : "…")};
          const std::string indent(std::size_t(number_width) + 4, ' ');
          const std::size_t step = columns > indent.size() + 8 ? columns - indent.size() : 8;
          for (std::size_t at = columns - 1; marked && at < codepointCount(whole); at += step) {
            rows_of_line.push_back(indent + firstCodepoints(dropCodepoints(whole, at), step));
          }
        }
      }
      for (const std::string& text : rows_of_line) {
        if (pen + line_height > y + height - margin / 2) break;
        if (marked) {
          fill(image, x + margin / 2, pen - code.size_px / 12, x + width - margin / 2,
               pen + line_height - code.size_px / 12, band);
        }
        burnText(image, x + margin, pen, text, style);
        pen += line_height;
      }
    }
    pen += line_height / 2;
  }
}

}  // namespace phong
