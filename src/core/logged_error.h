// Failures as a user sees them: one line, and where the details are.
//
// Bad input is an InputError (exit 2). Anything else that escapes is unexpected (exit 1): the
// project's own std::runtime_error messages and the operating system's (a file that cannot be
// written, a full disk) are fit to show; out of memory is said so; the text of any other
// exception (std::length_error's "vector::_M_default_append", std::stod's "stod", yaml-cpp's)
// is an internal detail that goes to a log file, never to the terminal.
#pragma once

#include <cxxabi.h>

#include <cstdlib>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>
#include <typeinfo>

namespace swarmsense {

// An unexpected failure in a run or campaign, already written in full to `log_path`; what()
// is the one-line summary (UserFacingText), `advice` what to do next (how to resume).
class LoggedError : public std::runtime_error {
 public:
  LoggedError(const std::string& summary, std::string advice, std::string log_path)
      : std::runtime_error(summary), advice_(std::move(advice)), log_path_(std::move(log_path)) {}
  const std::string& advice() const { return advice_; }
  const std::string& log_path() const { return log_path_; }

 private:
  std::string advice_;
  std::string log_path_;
};

// True when the exception's own text is meant for a user (see above).
inline bool HasUserFacingText(const std::exception& e) {
  return typeid(e) == typeid(std::runtime_error) || typeid(e) == typeid(LoggedError) ||
         dynamic_cast<const std::system_error*>(&e) != nullptr;
}

// One line about an unexpected exception: its text when it is meant for a user, "out of
// memory", or "internal error".
inline std::string UserFacingText(const std::exception& e) {
  if (HasUserFacingText(e)) return e.what();
  if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory";
  return "internal error";
}

// The exception's type and text, for a log file.
inline std::string LogText(const std::exception& e) {
  int status = 0;
  char* name = abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status);
  const std::string type = status == 0 && name ? name : typeid(e).name();
  std::free(name);
  return type + ": " + e.what();
}

}  // namespace swarmsense
