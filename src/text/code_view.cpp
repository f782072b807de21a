#include "text/code_view.h"

#include <algorithm>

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
      p[3] = 255;
    }
  }
}

std::string untabbed(const std::string& line) {
  std::string out;
  for (char c : line) out += c == '\t' ? std::string("  ") : std::string(1, c);
  return out;
}

std::size_t codepointCount(const std::string& text) {
  std::size_t count = 0;
  for (unsigned char c : text) count += (c & 0xC0) != 0x80 ? 1 : 0;
  return count;
}

// The first `count` characters of `text` (UTF-8), and what follows them.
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

int numberWidth(const CodeExcerpt& excerpt) {
  const int last = excerpt.first_line + std::max(int(excerpt.lines.size()) - 1, 0);
  return int(std::to_string(last).size());
}

std::string numbered(const CodeExcerpt& excerpt, int line) {
  std::string number = std::to_string(excerpt.first_line + line);
  number.insert(0, std::size_t(std::max(0, numberWidth(excerpt) - int(number.size()))), ' ');
  return number + "  " + untabbed(excerpt.lines[std::size_t(line)]);
}

int rowCount(const CodeExcerpt& excerpt, int line, std::size_t columns, bool wrap_all) {
  return int(codeRows(excerpt, line, columns, wrap_all).size());
}

// The lines of an excerpt shown in at most `rows` rows: all, or a window around the highlighted
// ones, an elision mark (-1) for each run left out.
std::vector<int> shownLines(const CodeExcerpt& excerpt, int rows, std::size_t columns,
                            bool wrap_all) {
  const int count = int(excerpt.lines.size());
  int total = 0;
  for (int i = 0; i < count; ++i) total += rowCount(excerpt, i, columns, wrap_all);
  std::vector<int> out;
  if (total <= rows) {
    for (int i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  // The window: from the first highlighted line to the last where that fits, else from the
  // first; then a line below, a line above, while it fits with a mark for each side left out.
  const auto first = std::find(excerpt.highlighted.begin(), excerpt.highlighted.end(), true);
  const int centre =
      first == excerpt.highlighted.end() ? 0 : int(first - excerpt.highlighted.begin());
  int last = centre;
  for (int i = centre; i < count; ++i) last = excerpt.highlighted[std::size_t(i)] ? i : last;
  int begin = centre, end = centre + 1, used = rowCount(excerpt, centre, columns, wrap_all);
  int span = 0;
  for (int i = centre; i <= last; ++i) span += rowCount(excerpt, i, columns, wrap_all);
  if (span + 2 <= rows) {
    end = last + 1;
    used = span;
  }
  for (bool below = true;; below = !below) {
    const int next = below ? end : begin - 1;
    if (next < 0 || next >= count) {
      if ((below ? begin - 1 : end) < 0 || (below ? begin - 1 : end) >= count) break;
      continue;
    }
    const int marks = (std::min(begin, next) > 0 ? 1 : 0) + (std::max(end, next + 1) < count);
    const int more = rowCount(excerpt, next, columns, wrap_all);
    if (used + more + marks > rows) break;
    used += more;
    if (below) {
      ++end;
    } else {
      --begin;
    }
  }
  if (begin > 0) out.push_back(-1);
  for (int i = begin; i < end; ++i) out.push_back(i);
  if (end < count) out.push_back(-1);
  return out;
}

}  // namespace

int codeColumnWidth(int slide_width) { return slide_width * 9 / 25; }  // 36 %

std::vector<std::string> codeRows(const CodeExcerpt& excerpt, int line, std::size_t columns,
                                  bool wrap_all) {
  if (line < 0) return {"  …"};
  const std::string text = numbered(excerpt, line);
  columns = std::max<std::size_t>(columns, 12);
  if (codepointCount(text) <= columns) return {text};
  if (!wrap_all && !excerpt.highlighted[std::size_t(line)]) {
    return {firstCodepoints(text, columns - 1) + "…"};
  }
  // A line the step is about (or every line, where they all fit so) is wrapped, whole, its rows
  // indented past the number: at a space where there is one in the row's second half (a name or
  // a number is never cut), else at the row's end.
  const std::string indent(std::size_t(numberWidth(excerpt)) + 4, ' ');
  std::vector<std::string> rows;
  std::string rest = text;
  for (std::size_t width = columns; !rest.empty(); width = columns - indent.size()) {
    if (!rows.empty()) rest = rest.substr(std::min(rest.find_first_not_of(' '), rest.size()));
    if (rest.empty()) break;
    std::size_t take = std::min(width, codepointCount(rest));
    if (take < codepointCount(rest)) {
      const std::string row = firstCodepoints(rest, width + 1);  // a space just past it counts
      const std::size_t space = row.rfind(' ');
      if (space != std::string::npos && codepointCount(row.substr(0, space)) >= width / 2) {
        take = codepointCount(row.substr(0, space));
      }
    }
    rows.push_back((rows.empty() ? "" : indent) + firstCodepoints(rest, take));
    rest = dropCodepoints(rest, take);
  }
  return rows;
}

CodeLayout layOutCode(const std::vector<CodeExcerpt>& excerpts, int width, int height, int smallest,
                      int largest) {
  // DejaVu Sans Mono's advance, as a share of its pixel height, measured from the font.
  TextStyle probe;
  probe.mono = true;
  probe.size_px = 100;
  const float advance = float(textWidth(std::string(20, 'M'), probe)) / (20.0f * 100.0f);
  std::size_t longest = 1;
  for (const CodeExcerpt& excerpt : excerpts) {
    for (int i = 0; i < int(excerpt.lines.size()); ++i) {
      longest = std::max(longest, codepointCount(numbered(excerpt, i)));
    }
  }
  CodeLayout layout;
  const auto setSize = [&](int px) {
    layout.line_px = std::max(1, px);
    layout.line_height = layout.line_px + std::max(1, layout.line_px / 6);
    layout.columns = std::size_t(float(width) / (advance * float(layout.line_px)));
  };
  const auto rowsNeeded = [&] {
    int rows = 0;
    for (const CodeExcerpt& excerpt : excerpts) {
      rows += 2;  // the title, and a gap
      for (int i = 0; i < int(excerpt.lines.size()); ++i) {
        rows += rowCount(excerpt, i, layout.columns, layout.wrap_all);
      }
    }
    return rows;
  };
  smallest = std::max(smallest, 1);
  largest = std::max(largest, smallest);
  // Every line whole, wrapped where long, at the largest size that fits: a short excerpt fills
  // the column at the caption's size instead of shrinking to its longest line.
  layout.wrap_all = true;
  for (int px = largest; px >= smallest; --px) {
    setSize(px);
    if (layout.columns >= kLeastWrappedColumns && rowsNeeded() * layout.line_height <= height) {
      for (const CodeExcerpt& excerpt : excerpts) {
        layout.shown.push_back(shownLines(excerpt, 1 << 30, layout.columns, true));
      }
      return layout;
    }
  }
  // Else the longest line in a row, within the bounds; then smaller while the rows overflow.
  layout.wrap_all = false;
  setSize(std::clamp(int(float(width) / (advance * float(longest))), smallest, largest));
  while (layout.line_px > smallest && rowsNeeded() * layout.line_height > height) {
    setSize(layout.line_px - 1);
  }
  const int room = height / std::max(layout.line_height, 1);
  const bool fits = rowsNeeded() <= room;
  // Where they do not fit, the rows are shared out evenly, less each title and gap.
  const int share = std::max(3, room / std::max(int(excerpts.size()), 1) - 2);
  for (const CodeExcerpt& excerpt : excerpts) {
    layout.shown.push_back(shownLines(excerpt, fits ? 1 << 30 : share, layout.columns, false));
  }
  return layout;
}

namespace {

int columnMargin(int width) { return std::max(4, width / 40); }

CodeLayout columnLayout(const std::vector<CodeExcerpt>& excerpts, int width, int height,
                        int slide_height) {
  const int margin = columnMargin(width);
  return layOutCode(excerpts, width - 2 * margin, height - 2 * margin,
                    std::max(10, slide_height / 60), std::max(10, slide_height / 30));
}

}  // namespace

int codeLinePixels(const std::vector<CodeExcerpt>& excerpts, int width, int height,
                   int slide_height) {
  if (excerpts.empty() || width < 40 || height < 40) return 0;
  return columnLayout(excerpts, width, height, slide_height).line_px;
}

void burnCode(ImageRGBA8& image, int x, int y, int width, int height,
              const std::vector<CodeExcerpt>& excerpts) {
  const unsigned char ground[3] = {22, 22, 28}, band[3] = {92, 70, 16};
  fill(image, x, y, x + width, y + height, ground);
  if (excerpts.empty() || width < 40 || height < 40) return;
  const int margin = columnMargin(width);
  const CodeLayout layout = columnLayout(excerpts, width, height, image.height);
  TextStyle code;
  code.mono = true;
  code.backing = false;
  code.size_px = layout.line_px;
  TextStyle title = code;
  title.mono = false;
  title.red = 255, title.green = 220, title.blue = 120;
  const int bottom = y + height - margin;  // no row past it
  int pen = y + margin;
  for (std::size_t e = 0; e < excerpts.size(); ++e) {
    const CodeExcerpt& excerpt = excerpts[e];
    if (pen + 2 * layout.line_height > bottom) break;  // a title with no line under it: none
    burnText(image, x + margin, pen, excerpt.title, title);
    pen += layout.line_height;
    for (int i : layout.shown[e]) {
      const bool marked = i >= 0 && excerpt.highlighted[std::size_t(i)];
      TextStyle style = code;
      if (!marked) style.red = style.green = style.blue = 190;
      for (const std::string& row : codeRows(excerpt, i, layout.columns, layout.wrap_all)) {
        if (pen + layout.line_height > bottom) break;
        if (marked) {
          fill(image, x + margin / 2, pen - layout.line_px / 12, x + width - margin / 2,
               pen + layout.line_height - layout.line_px / 12, band);
        }
        burnText(image, x + margin, pen, row, style);
        pen += layout.line_height;
      }
    }
    pen += layout.line_height;
  }
}

}  // namespace phong
