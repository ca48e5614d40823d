// Small text helpers shared by the Core's file readers (materials, KES loops).
#pragma once

#include <string>

namespace cloth
{

/// The string without leading and trailing blanks (spaces, tabs, CR).
inline std::string trim(const std::string& s)
{
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos)
  {
    return "";
  }
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

} // namespace cloth
