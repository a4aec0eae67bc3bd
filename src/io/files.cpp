/// @file files.cpp
/// Files replaced as a whole: a temporary file and a rename.
#include "mrmps/io/files.hpp"

#include <cstdio>
#include <fstream>

#include "mrmps/errors.hpp"

namespace mrmps {

void commit_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw RunError("cannot rename " + tmp + " to " + path);
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw RunError("cannot write " + tmp);
  }
  commit_file(tmp, path);
}

}  // namespace mrmps
