// The edits of mutateText, each a small function of the text and the generator.
#include "TextMutator.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cloth
{
namespace fuzz
{

namespace
{

/// Numbers at and past the edges of double and int, and things that almost
/// parse as numbers.
const std::vector<std::string>& extremeNumbers()
{
  static const std::vector<std::string> numbers = { "1e308", "-1e308", "1.8e308", "1e309", "nan", "NaN", "-nan",
    "inf", "-inf", "infinity", "-0", "0", "-0.0", "4.9e-324", "2.2250738585072014e-308", "1e-320", "1e-400",
    "0x1p-1074", "0x1.fffffffffffffp+1023", "99999999999999999999999999", "2147483648", "-2147483649",
    "9223372036854775808", "1e99999", "1e", ".", "-", "+", "1.2.3", "1,5", "", " " };
  return numbers;
}

/// Bytes that mean something to the readers (separators, comments, units,
/// quotes) and some that mean nothing (NUL, high bytes).
const std::string& specialBytes()
{
  static const std::string bytes = std::string("=#,[]\"*/^ \t\r\n;:%-+.eE0123456789") + '\0' + "\x7f\xff\xc3\xa9";
  return bytes;
}

std::size_t pick(std::mt19937_64& rng, std::size_t count)
{
  return count == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, count - 1)(rng);
}

std::vector<std::string> splitLines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    lines.push_back(line);
  }
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines)
{
  std::string text;
  for (const std::string& line : lines)
  {
    text += line + '\n';
  }
  return text;
}

void flipBit(std::string& text, std::mt19937_64& rng)
{
  if (!text.empty())
  {
    text[pick(rng, text.size())] ^= static_cast<char>(1u << pick(rng, 8));
  }
}

void insertBytes(std::string& text, std::mt19937_64& rng)
{
  const std::size_t count = 1 + pick(rng, 4);
  for (std::size_t k = 0; k < count; ++k)
  {
    text.insert(text.begin() + static_cast<std::ptrdiff_t>(pick(rng, text.size() + 1)),
      specialBytes()[pick(rng, specialBytes().size())]);
  }
}

void eraseBytes(std::string& text, std::mt19937_64& rng)
{
  if (!text.empty())
  {
    const std::size_t first = pick(rng, text.size());
    text.erase(first, 1 + pick(rng, 16));
  }
}

/// Repeats, drops or swaps whole lines (a key given twice, a missing header).
void editLines(std::string& text, std::mt19937_64& rng)
{
  std::vector<std::string> lines = splitLines(text);
  if (lines.empty())
  {
    return;
  }
  const std::size_t a = pick(rng, lines.size()), b = pick(rng, lines.size());
  switch (pick(rng, 3))
  {
    case 0:
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(b), lines[a]);
      break;
    case 1:
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(a));
      break;
    default:
      std::swap(lines[a], lines[b]);
  }
  text = joinLines(lines);
}

/// Where the numbers of the text are: [first, last) of each run of digits,
/// with its sign, point and exponent.
std::vector<std::pair<std::size_t, std::size_t>> numberSpans(const std::string& text)
{
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  auto inNumber = [&](std::size_t k) {
    const char c = text[k];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+';
  };
  for (std::size_t k = 0; k < text.size(); ++k)
  {
    if (!std::isdigit(static_cast<unsigned char>(text[k])))
    {
      continue;
    }
    std::size_t first = k;
    while (first > 0 && inNumber(first - 1))
    {
      --first;
    }
    std::size_t last = k;
    while (last < text.size() && inNumber(last))
    {
      ++last;
    }
    spans.emplace_back(first, last);
    k = last;
  }
  return spans;
}

/// One of the text's numbers replaced by an extreme one, or one inserted.
void spliceNumber(std::string& text, std::mt19937_64& rng)
{
  const std::string& number = extremeNumbers()[pick(rng, extremeNumbers().size())];
  const auto spans = numberSpans(text);
  if (spans.empty() || pick(rng, 8) == 0)
  {
    text.insert(pick(rng, text.size() + 1), number);
    return;
  }
  const auto [first, last] = spans[pick(rng, spans.size())];
  text.replace(first, last - first, number);
}

/// A line of up to 100 000 bytes (log-uniform, so most stay short and the
/// loop stays fast): one character, a number or a cell repeated.
void insertLongLine(std::string& text, std::mt19937_64& rng)
{
  static const std::vector<std::string> pieces = { "9", "a", ",", " ", "=", "1e308,", "nan ", "\"", "#" };
  const std::string& piece = pieces[pick(rng, pieces.size())];
  const double bytes = std::pow(10.0, std::uniform_real_distribution<double>(0.0, 5.0)(rng));
  const std::size_t repeats = 1 + static_cast<std::size_t>(bytes) / piece.size();
  std::string line;
  line.reserve(repeats * piece.size() + 1);
  for (std::size_t k = 0; k < repeats; ++k)
  {
    line += piece;
  }
  std::vector<std::string> lines = splitLines(text);
  const std::size_t at = pick(rng, lines.size() + 1);
  if (at < lines.size() && pick(rng, 2) == 0)
  {
    lines[at] += line; // a long value after a key
  }
  else
  {
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), line);
  }
  text = joinLines(lines);
}

void truncate(std::string& text, std::mt19937_64& rng)
{
  text.resize(pick(rng, text.size() + 1));
}

/// A line of another corpus text (a key or a row in a file where it does not
/// belong), or a word of one in this text.
void crossOver(std::string& text, const std::vector<std::string>& corpus, std::mt19937_64& rng)
{
  const std::vector<std::string> other = splitLines(corpus[pick(rng, corpus.size())]);
  if (other.empty())
  {
    return;
  }
  const std::string& line = other[pick(rng, other.size())];
  std::vector<std::string> lines = splitLines(text);
  if (pick(rng, 2) == 0)
  {
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(pick(rng, lines.size() + 1)), line);
    text = joinLines(lines);
    return;
  }
  std::istringstream words(line);
  std::vector<std::string> split;
  for (std::string w; words >> w;)
  {
    split.push_back(w);
  }
  if (!split.empty())
  {
    text.insert(pick(rng, text.size() + 1), split[pick(rng, split.size())]);
  }
}

} // namespace

std::vector<std::string> readCorpus(const std::vector<std::string>& paths)
{
  std::vector<std::string> texts;
  for (const std::string& path : paths)
  {
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
      throw std::runtime_error("cannot read the corpus file " + path);
    }
    std::ostringstream text;
    text << in.rdbuf();
    texts.push_back(text.str());
  }
  return texts;
}

std::string mutateText(const std::vector<std::string>& corpus, std::mt19937_64& rng)
{
  std::string text = corpus[pick(rng, corpus.size())];
  const std::size_t edits = pick(rng, 16) == 0 ? 0 : 1 + pick(rng, 8);
  for (std::size_t k = 0; k < edits; ++k)
  {
    switch (pick(rng, 9))
    {
      case 0: flipBit(text, rng); break;
      case 1: insertBytes(text, rng); break;
      case 2: eraseBytes(text, rng); break;
      case 3: editLines(text, rng); break;
      case 4: // numbers are what the readers check most, so twice as often
      case 5: spliceNumber(text, rng); break;
      case 6: insertLongLine(text, rng); break;
      case 7: pick(rng, 4) == 0 ? truncate(text, rng) : crossOver(text, corpus, rng); break;
      default: crossOver(text, corpus, rng);
    }
  }
  return text;
}

} // namespace fuzz
} // namespace cloth
