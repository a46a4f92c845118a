#pragma once

#include <stdexcept>
#include <string>

namespace roost::motion {

// A bad conf/ file: the message reads "FILE:LINE: what" (or "FILE:LINE:COL: what").
class MotionFileError : public std::runtime_error {
 public:
  MotionFileError(std::string file, int line, const std::string& what, int column = 0)
      : std::runtime_error(format(file, line, what, column)),
        file_(std::move(file)),
        line_(line),
        column_(column) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& what, int column);

  std::string file_;
  int line_;
  int column_;
};

}  // namespace roost::motion
