// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_PLY_PRESCAN_H
#define CGAL_FLOWREP_INTERNAL_PLY_PRESCAN_H

/// \file ply_prescan.h
/// A structural check of a PLY file before CGAL's reader sees it, used by
/// `CGAL::FlowRep::read_mesh()`. CGAL 5.5.1's `PLY_reader` dereferences
/// `m_elements.back()` when a `property` line comes before any `element` line
/// (undefined behaviour: found by the fuzzer, doc/reliability.md), resizes a list
/// to whatever count the file announces before reading it (a few bytes can ask for
/// gigabytes), and loops `count` times over an element with no properties. This
/// pass walks the header and the body without storing anything, so CGAL only ever
/// reads a file whose every list fits in the bytes that follow.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

struct Ply_property_layout
{
  std::size_t size = 0;        // bytes of a scalar (binary), or of a list's items
  std::size_t count_size = 0;  // bytes of a list's count; 0 for a scalar
  bool count_signed = false;
};

struct Ply_element_layout
{
  std::string name;
  unsigned long long count = 0;
  std::vector<Ply_property_layout> properties;
};

// Bytes of a PLY scalar type name; 0 when unknown. `is_signed` tells signed integers.
inline std::size_t ply_type_size(const std::string& t, bool& is_signed)
{
  is_signed = (t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32");
  if(t == "char" || t == "int8" || t == "uchar" || t == "uint8")
    return 1;
  if(t == "short" || t == "int16" || t == "ushort" || t == "uint16")
    return 2;
  if(t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if(t == "double" || t == "float64")
    return 8;
  return 0;
}

// Reads an unsigned/signed integer of `size` bytes; negative values come back as -1.
inline bool read_ply_count(std::istream& in, std::size_t size, bool is_signed, bool big_endian, long long& value)
{
  unsigned char b[4] = {0, 0, 0, 0};
  if(!in.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(size)))
    return false;
  unsigned long long u = 0;
  for(std::size_t k = 0; k < size; ++k)
    u |= static_cast<unsigned long long>(b[big_endian ? size - 1 - k : k]) << (8 * k);
  const bool negative = is_signed && (b[big_endian ? 0 : size - 1] & 0x80);
  value = negative ? -1 : static_cast<long long>(u);
  return true;
}

/// Checks the header (`ply`, a known `format`, every `property` inside an `element`, known
/// types, `end_header`) and walks the body, checking that each list count is non-negative and
/// that its items fit in the rest of the file. `file_size` is the size of the stream in bytes.
/// Returns `false` with `message` set (prefixed "line N: " in the header, where `error_line`
/// is set to N; 0 in the body) when the file is malformed.
inline bool prescan_ply(std::istream& in, std::size_t file_size, std::string& message, std::size_t& error_line)
{
  std::string line;
  std::size_t line_number = 0;
  auto fail = [&](const std::string& what) {
    error_line = line_number;
    message = (line_number > 0 ? "line " + std::to_string(line_number) + ": " : std::string()) + what;
    return false;
  };
  if(!std::getline(in, line) || (line != "ply" && line != "ply\r"))
    return fail("not a valid PLY polygon file (the first line is not 'ply')");
  ++line_number;
  enum { ASCII, LITTLE, BIG } format = ASCII;
  bool have_format = false, have_end = false;
  std::vector<Ply_element_layout> elements;
  while(std::getline(in, line))
  {
    ++line_number;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream iss(line);
    std::string keyword;
    if(!(iss >> keyword))
      return fail("empty header line");
    if(keyword == "format")
    {
      std::string f;
      iss >> f;
      if(f == "ascii") format = ASCII;
      else if(f == "binary_little_endian") format = LITTLE;
      else if(f == "binary_big_endian") format = BIG;
      else return fail("unknown PLY format '" + f.substr(0, 32) + "'");
      have_format = true;
    }
    else if(keyword == "element")
    {
      Ply_element_layout e;
      std::string count;
      if(!(iss >> e.name >> count) || count.find_first_not_of("0123456789") != std::string::npos ||
         count.size() > 18)
        return fail("expected 'element <name> <count>'");
      e.count = std::stoull(count);
      elements.push_back(e);
    }
    else if(keyword == "property")
    {
      if(elements.empty())
        return fail("'property' before any 'element'");
      std::string type;
      iss >> type;
      Ply_property_layout p;
      bool is_signed = false;
      if(type == "list")
      {
        std::string count_type, item_type;
        iss >> count_type >> item_type;
        p.count_size = ply_type_size(count_type, p.count_signed);
        p.size = ply_type_size(item_type, is_signed);
        if(p.count_size == 0 || p.size == 0 || count_type == "float" || count_type == "float32" ||
           count_type == "double" || count_type == "float64")
          return fail("unsupported list types '" + count_type.substr(0, 16) + " " + item_type.substr(0, 16) + "'");
      }
      else if((p.size = ply_type_size(type, is_signed)) == 0)
        return fail("unknown property type '" + type.substr(0, 16) + "'");
      std::string name;
      if(!(iss >> name))
        return fail("property without a name");
      elements.back().properties.push_back(p);
    }
    else if(keyword == "end_header")
    {
      have_end = true;
      break;
    }
    else if(keyword != "comment" && keyword != "obj_info")
      return fail("unknown header keyword '" + keyword.substr(0, 16) + "'");
  }
  if(!have_format)
    return fail("no 'format' line in the header");
  if(!have_end)
    return fail("the header has no 'end_header'");

  line_number = 0;  // body positions are not lines in binary files
  const std::streamoff body_start = in.tellg();
  if(body_start < 0)
    return fail("cannot locate the end of the header");
  // Binary: the position is tracked by hand (tellg/seekg cost a system call each).
  unsigned long long pos = static_cast<unsigned long long>(body_start);
  auto left = [&]() -> unsigned long long { return pos <= file_size ? file_size - pos : 0; };
  for(const Ply_element_layout& e : elements)
  {
    if(e.count > 0 && e.properties.empty())
      return fail("element '" + e.name.substr(0, 32) + "' has " + std::to_string(e.count) + " entries but no properties");
    for(unsigned long long i = 0; i < e.count; ++i)
      for(const Ply_property_layout& p : e.properties)
      {
        auto where = [&]() { return "element '" + e.name.substr(0, 32) + "' entry " + std::to_string(i); };
        auto ends_at = [&]() {
          return fail("the file ends at " + where() + " (the header announces " + std::to_string(e.count) + ")");
        };
        if(format == ASCII)
        {
          std::string token;
          if(!(in >> token))
            return ends_at();
          if(p.count_size == 0)
            continue;
          if(token.find_first_not_of("0123456789") != std::string::npos || token.size() > 18)
            return fail(where() + ": list count '" + token.substr(0, 16) + "' is not a non-negative integer");
          const unsigned long long n = std::stoull(token);
          if(n > file_size / 2)  // each item takes at least a digit and a separator
            return fail(where() + ": a list of " + token + " items does not fit in the file");
          for(unsigned long long k = 0; k < n; ++k)
            if(!(in >> token))
              return fail("the file ends inside " + where());
        }
        else
        {
          if(p.count_size == 0)
          {
            if(p.size > left())
              return ends_at();
            in.ignore(static_cast<std::streamsize>(p.size));
            pos += p.size;
            continue;
          }
          long long n = 0;
          if(p.count_size > left() || !read_ply_count(in, p.count_size, p.count_signed, format == BIG, n))
            return ends_at();
          pos += p.count_size;
          if(n < 0)
            return fail(where() + ": negative list count");
          if(static_cast<unsigned long long>(n) > left() / p.size)
            return fail(where() + ": a list of " + std::to_string(n) + " items does not fit in the rest of the file");
          in.ignore(static_cast<std::streamsize>(static_cast<unsigned long long>(n) * p.size));
          pos += static_cast<unsigned long long>(n) * p.size;
        }
      }
  }
  return true;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_PLY_PRESCAN_H
