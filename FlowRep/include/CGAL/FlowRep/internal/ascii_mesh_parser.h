// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_ASCII_MESH_PARSER_H
#define CGAL_FLOWREP_INTERNAL_ASCII_MESH_PARSER_H

/// \file ascii_mesh_parser.h
/// Strict line-based parsers for ASCII OBJ and OFF polygon soups (and a strict
/// parser for binary OFF), used by `CGAL::FlowRep::read_mesh()`. They exist because
/// the CGAL 5.5.1 OBJ reader accepts a face index one past the last vertex,
/// truncates a face at a malformed index (`f 1 2 x` becomes a 2-gon), drops every
/// index after a TAB, and neither reader says on which line a file is broken; and
/// because CGAL's binary OFF reader allocates what a face's vertex count announces
/// before reading it (a 100-byte file asked for 4.7 GB under the fuzzer,
/// doc/reliability.md) and skips the per-face colour count of the format.

#include <algorithm>
#include <array>
#include <cmath>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// What went wrong while parsing; mirrors the parse-level codes of `Mesh_read_status`.
enum class Ascii_parse_status { OK, PARSE_ERROR, NON_FINITE_COORDINATES };

/// A polygon soup in file order, with the 1-based line of every vertex and face.
struct Ascii_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > faces;
  std::vector<std::size_t> point_lines;
  std::vector<std::size_t> face_lines;

  Ascii_parse_status status = Ascii_parse_status::OK;
  std::size_t line = 0;        // offending line (1-based), 0 if none
  std::string message;         // empty when OK
};

// The characters `std::istream >> std::string` skips in the classic locale.
inline bool is_token_space(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

// Splits `line` up to its first '#' (a comment) at whitespace into `tokens`, reusing the
// strings already there: one line after another, the parse allocates next to nothing.
inline void split_tokens(const std::string& line, std::vector<std::string>& tokens)
{
  const std::size_t end = (std::min)(line.find('#'), line.size());
  std::size_t n = 0;
  for(std::size_t i = 0;;)
  {
    while(i < end && is_token_space(line[i]))
      ++i;
    if(i == end)
      break;
    std::size_t j = i;
    while(j < end && !is_token_space(line[j]))
      ++j;
    if(n == tokens.size())
      tokens.emplace_back();
    tokens[n++].assign(line, i, j - i);
    i = j;
  }
  tokens.resize(n);
}

// Whole-token conversion; accepts "nan"/"inf" (reported separately as non-finite).
inline bool parse_double(const std::string& token, double& value)
{
  if(token.empty())
    return false;
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if(end != begin + token.size())
    return false;
  if(errno == ERANGE && std::isfinite(value))  // underflow to (sub)normal: fine
    errno = 0;
  if(errno == ERANGE)                           // overflow: treat as infinite
    value = std::numeric_limits<double>::infinity();
  return true;
}

// The first `size` characters of `begin` as a whole integer; `begin[size]` must not be a digit.
inline bool parse_long(const char* begin, std::size_t size, long long& value)
{
  if(size == 0)
    return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(begin, &end, 10);
  return end == begin + size && errno == 0;
}

inline bool parse_long(const std::string& token, long long& value)
{
  return parse_long(token.c_str(), token.size(), value);
}

inline bool fail(Ascii_soup& soup, Ascii_parse_status status, std::size_t line, const std::string& what)
{
  soup.status = status;
  soup.line = line;
  soup.message = "line " + std::to_string(line) + ": " + what;
  return false;
}

// Parses x y z from tokens[first..]; reports non-numeric and non-finite values.
inline bool parse_point(Ascii_soup& soup, const std::vector<std::string>& tokens, std::size_t first,
                        bool homogeneous, std::size_t line, const char* what)
{
  const std::size_t needed = homogeneous ? 4 : 3;
  if(tokens.size() < first + needed)
    return fail(soup, Ascii_parse_status::PARSE_ERROR, line,
                std::string(what) + " needs " + std::to_string(needed) + " coordinates, found " +
                std::to_string(tokens.size() - first));
  std::array<double, 4> c{{0, 0, 0, 1}};
  for(std::size_t k = 0; k < needed; ++k)
  {
    if(!parse_double(tokens[first + k], c[k]))
      return fail(soup, Ascii_parse_status::PARSE_ERROR, line,
                  std::string(what) + " coordinate '" + tokens[first + k] + "' is not a number");
    if(!std::isfinite(c[k]))
      return fail(soup, Ascii_parse_status::NON_FINITE_COORDINATES, line,
                  std::string(what) + " " + std::to_string(soup.points.size()) +
                  " has a non-finite coordinate '" + tokens[first + k] + "'");
  }
  if(homogeneous)
  {
    if(c[3] == 0)
      return fail(soup, Ascii_parse_status::NON_FINITE_COORDINATES, line,
                  std::string(what) + " " + std::to_string(soup.points.size()) +
                  " has homogeneous weight 0 (a point at infinity)");
    c[0] /= c[3]; c[1] /= c[3]; c[2] /= c[3];
  }
  soup.points.push_back({{c[0], c[1], c[2]}});
  soup.point_lines.push_back(line);
  return true;
}

inline bool is_ignored_obj_statement(const std::string& s)
{
  // Valid OBJ statements that carry nothing FlowRep uses (same list as CGAL's reader).
  static const std::set<std::string> ignored = {
    "vt", "vn", "vp", "l", "p", "o", "g", "s", "mg", "usemtl", "mtllib", "bevel", "lod", "ctech",
    "c_interp", "usemap", "maplib", "stech", "d_interp", "shadow_obj", "trace_obj", "cstype", "deg",
    "step", "bmat", "con", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end",
    "bsp", "bzp", "cdc", "cdp", "res"};
  return ignored.count(s) > 0;
}

/// Parses an ASCII OBJ stream: `v x y z [w | r g b]`, `f i[/t][/n] ...` with 1-based or
/// negative (relative) indices; other known statements are skipped; anything else is an error.
inline Ascii_soup parse_obj(std::istream& in)
{
  Ascii_soup soup;
  std::string raw;
  std::size_t line = 0;
  std::vector<std::pair<std::size_t, long long> > forward_refs; // (face, 1-based index) to check at the end
  std::vector<std::string> tokens;
  while(std::getline(in, raw))
  {
    ++line;
    split_tokens(raw, tokens);
    if(tokens.empty())
      continue;
    const std::string& s = tokens[0];
    if(s == "v")
    {
      if(!parse_point(soup, tokens, 1, false, line, "vertex"))
        return soup;
    }
    else if(s == "f")
    {
      std::vector<std::size_t> face;
      for(std::size_t k = 1; k < tokens.size(); ++k)
      {
        const std::string& t = tokens[k];
        const std::size_t index_size = (std::min)(t.find('/'), t.size());
        long long i = 0;
        if(!parse_long(t.c_str(), index_size, i))
        {
          fail(soup, Ascii_parse_status::PARSE_ERROR, line, "face index '" + t + "' is not an integer");
          return soup;
        }
        if(i == 0)
        {
          fail(soup, Ascii_parse_status::PARSE_ERROR, line, "face index 0 (OBJ indices start at 1)");
          return soup;
        }
        if(i < 0)
        {
          const long long resolved = static_cast<long long>(soup.points.size()) + i;
          if(resolved < 0)
          {
            fail(soup, Ascii_parse_status::PARSE_ERROR, line,
                 "relative face index " + t.substr(0, index_size) + " points before the first vertex");
            return soup;
          }
          face.push_back(static_cast<std::size_t>(resolved));
        }
        else
        {
          face.push_back(static_cast<std::size_t>(i - 1));
          forward_refs.emplace_back(soup.faces.size(), i);
        }
      }
      soup.faces.push_back(std::move(face));
      soup.face_lines.push_back(line);
    }
    else if(is_ignored_obj_statement(s))
    {
    }
    else
    {
      std::string shown = s.substr(0, 16);
      for(char& c : shown)
        if(static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
          c = '?';
      fail(soup, Ascii_parse_status::PARSE_ERROR, line, "unknown OBJ statement '" + shown + "'");
      return soup;
    }
  }
  for(const auto& ref : forward_refs)
    if(ref.second > static_cast<long long>(soup.points.size()))
    {
      fail(soup, Ascii_parse_status::PARSE_ERROR, soup.face_lines[ref.first],
           "face index " + std::to_string(ref.second) + " exceeds the vertex count " +
           std::to_string(soup.points.size()));
      return soup;
    }
  return soup;
}

// Reads one big-endian 32-bit word; false at end of file.
inline bool read_be32(std::istream& in, std::uint32_t& word)
{
  unsigned char b[4];
  if(!in.read(reinterpret_cast<char*>(b), 4))
    return false;
  word = (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
  return true;
}

inline bool read_be_int32(std::istream& in, long long& value)
{
  std::uint32_t w = 0;
  if(!read_be32(in, w))
    return false;
  value = w >= 0x80000000u ? static_cast<long long>(w) - 0x100000000LL : static_cast<long long>(w);
  return true;
}

inline bool read_be_float32(std::istream& in, double& value)
{
  std::uint32_t w = 0;
  if(!read_be32(in, w))
    return false;
  float f;
  std::memcpy(&f, &w, sizeof f);
  value = f;
  return true;
}

inline bool fail_binary(Ascii_soup& soup, Ascii_parse_status status, const std::string& what)
{
  soup.status = status;
  soup.line = 0;
  soup.message = "binary OFF: " + what;
  return false;
}

/// Parses the body of a binary OFF file (Geomview layout, all words big-endian), the stream
/// positioned just after the `[ST][C][N][4]OFF BINARY` line: int32 counts nv nf ne; per vertex
/// float32 x y z [w] [nx ny nz] [r g b a] [s t]; per face int32 k, k int32 indices, int32
/// colour count c in [0, 4], c float32. Nothing is allocated ahead of the bytes read, so a
/// count announcing more than the file holds only runs into its end.
inline void parse_binary_off(std::istream& in, bool textures, bool colours, bool normals, bool homogeneous,
                             Ascii_soup& soup)
{
  long long nv = 0, nf = 0, ne = 0;
  if(!read_be_int32(in, nv) || !read_be_int32(in, nf) || !read_be_int32(in, ne))
  {
    fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "file ends before the vertex and face counts");
    return;
  }
  if(nv < 0 || nf < 0)
  {
    fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "negative vertex or face count");
    return;
  }
  const int extra = (normals ? 3 : 0) + (colours ? 4 : 0) + (textures ? 2 : 0);
  for(long long i = 0; i < nv; ++i)
  {
    std::array<double, 4> c{{0, 0, 0, 1}};
    for(int k = 0; k < (homogeneous ? 4 : 3); ++k)
      if(!read_be_float32(in, c[k]))
      {
        fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "file ends after " + std::to_string(i) + " of " +
                    std::to_string(nv) + " vertices");
        return;
      }
    double ignored = 0;
    for(int k = 0; k < extra; ++k)
      if(!read_be_float32(in, ignored))
      {
        fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "file ends inside vertex " + std::to_string(i));
        return;
      }
    if(homogeneous && c[3] == 0)
    {
      fail_binary(soup, Ascii_parse_status::NON_FINITE_COORDINATES,
                  "vertex " + std::to_string(i) + " has homogeneous weight 0 (a point at infinity)");
      return;
    }
    if(homogeneous)
    {
      c[0] /= c[3]; c[1] /= c[3]; c[2] /= c[3];
    }
    if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
    {
      fail_binary(soup, Ascii_parse_status::NON_FINITE_COORDINATES,
                  "vertex " + std::to_string(i) + " has a non-finite coordinate");
      return;
    }
    soup.points.push_back({{c[0], c[1], c[2]}});
  }
  for(long long i = 0; i < nf; ++i)
  {
    long long k = 0;
    if(!read_be_int32(in, k))
    {
      fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "file ends after " + std::to_string(i) + " of " +
                  std::to_string(nf) + " faces");
      return;
    }
    if(k < 0)
    {
      fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "face " + std::to_string(i) + " has a negative vertex count");
      return;
    }
    std::vector<std::size_t> face;
    for(long long j = 0; j < k; ++j)
    {
      long long id = 0;
      if(!read_be_int32(in, id))
      {
        fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "file ends inside face " + std::to_string(i));
        return;
      }
      if(id < 0 || id >= nv)
      {
        fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "face " + std::to_string(i) + " index " +
                    std::to_string(id) + " is outside [0, " + std::to_string(nv) + ")");
        return;
      }
      face.push_back(static_cast<std::size_t>(id));
    }
    long long n_colour = 0;
    if(!read_be_int32(in, n_colour) || n_colour < 0 || n_colour > 4)
    {
      fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "face " + std::to_string(i) +
                  " lacks a colour count in [0, 4] after its indices");
      return;
    }
    double ignored = 0;
    for(long long j = 0; j < n_colour; ++j)
      if(!read_be_float32(in, ignored))
      {
        fail_binary(soup, Ascii_parse_status::PARSE_ERROR, "file ends inside face " + std::to_string(i));
        return;
      }
    soup.faces.push_back(std::move(face));
  }
}

/// Parses an ASCII OFF stream (header `[ST][C][N][4]OFF`, counts, one vertex per line,
/// faces `k i_1 ... i_k [colour]`, one per line or one spanning several lines: the
/// colour of a face can then only follow its last index on the same line); a `BINARY`
/// header hands the rest to
/// `parse_binary_off()`.
inline Ascii_soup parse_off(std::istream& in)
{
  Ascii_soup soup;
  std::string raw;
  std::size_t line = 0;

  // Next non-empty line (comments stripped); false at end of file.
  std::vector<std::string> tokens;
  auto next_line = [&]() -> bool {
    while(std::getline(in, raw))
    {
      ++line;
      split_tokens(raw, tokens);
      if(!tokens.empty())
        return true;
    }
    return false;
  };

  if(!next_line())
  {
    fail(soup, Ascii_parse_status::PARSE_ERROR, line == 0 ? 1 : line, "empty file, expected an OFF header");
    return soup;
  }
  std::string keyword = tokens[0];
  const std::size_t off_pos = keyword.size() >= 3 ? keyword.size() - 3 : std::string::npos;
  if(off_pos == std::string::npos || keyword.compare(off_pos, 3, "OFF") != 0 ||
     keyword.substr(0, off_pos).find_first_not_of("STCN4") != std::string::npos)
  {
    fail(soup, Ascii_parse_status::PARSE_ERROR, line, "expected an OFF header, found '" +
         keyword.substr(0, 16) + "'");
    return soup;
  }
  const bool homogeneous = keyword.find('4') < off_pos;
  std::vector<std::string> counts(tokens.begin() + 1, tokens.end());
  if(!counts.empty() && counts[0] == "BINARY")
  {
    const std::string flags = keyword.substr(0, off_pos);
    parse_binary_off(in, flags.find("ST") != std::string::npos, flags.find('C') != std::string::npos,
                     flags.find('N') != std::string::npos, homogeneous, soup);
    return soup;
  }
  if(counts.empty())
  {
    if(!next_line())
    {
      fail(soup, Ascii_parse_status::PARSE_ERROR, line, "unexpected end of file, expected the vertex and face counts");
      return soup;
    }
    counts = tokens;
  }
  long long nv = -1, nf = -1;
  if(counts.size() < 2 || !parse_long(counts[0], nv) || !parse_long(counts[1], nf) || nv < 0 || nf < 0)
  {
    fail(soup, Ascii_parse_status::PARSE_ERROR, line, "expected vertex and face counts 'nv nf [ne]'");
    return soup;
  }

  for(long long i = 0; i < nv; ++i)
  {
    if(!next_line())
    {
      fail(soup, Ascii_parse_status::PARSE_ERROR, line, "unexpected end of file after " + std::to_string(i) +
           " of " + std::to_string(nv) + " vertices");
      return soup;
    }
    if(!parse_point(soup, tokens, 0, homogeneous, line, "vertex"))
      return soup;
  }
  for(long long i = 0; i < nf; ++i)
  {
    if(!next_line())
    {
      fail(soup, Ascii_parse_status::PARSE_ERROR, line, "unexpected end of file after " + std::to_string(i) +
           " of " + std::to_string(nf) + " faces");
      return soup;
    }
    long long k = 0;
    if(!parse_long(tokens[0], k) || k < 0)
    {
      fail(soup, Ascii_parse_status::PARSE_ERROR, line, "face size '" + tokens[0] + "' is not a count");
      return soup;
    }
    // A face may span several lines (libigl's and MeshLab's readers accept that, and some
    // writers wrap long faces): the indices are read on across line ends until k are there.
    const std::size_t face_line = line;
    if(static_cast<long long>(tokens.size()) - 1 < k)
    {
      std::vector<std::string> face_tokens(tokens);
      while(static_cast<long long>(face_tokens.size()) - 1 < k && next_line())
        face_tokens.insert(face_tokens.end(), tokens.begin(), tokens.end());
      if(static_cast<long long>(face_tokens.size()) - 1 < k)
      {
        fail(soup, Ascii_parse_status::PARSE_ERROR, face_line, "face announces " + std::to_string(k) +
             " vertices but lists " + std::to_string(face_tokens.size() - 1) + " before the end of the file");
        return soup;
      }
      tokens.swap(face_tokens);
    }
    std::vector<std::size_t> face;
    for(long long j = 1; j <= k; ++j)
    {
      long long id = 0;
      if(!parse_long(tokens[j], id))
      {
        fail(soup, Ascii_parse_status::PARSE_ERROR, line, "face index '" + tokens[j] + "' is not an integer");
        return soup;
      }
      if(id < 0 || id >= nv)
      {
        fail(soup, Ascii_parse_status::PARSE_ERROR, line, "face index " + tokens[j] +
             " is outside [0, " + std::to_string(nv) + ")");
        return soup;
      }
      face.push_back(static_cast<std::size_t>(id));
    }
    soup.faces.push_back(std::move(face));
    soup.face_lines.push_back(face_line);
  }
  return soup;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_ASCII_MESH_PARSER_H
