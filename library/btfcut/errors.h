// The exception hierarchy of btfcut: every error names what failed and where.
// Tools catch btf::Error at main() and map it to an exit code (UsageError -> 2, others -> 1).
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace btf {

// Base of everything we throw on purpose. what() is a complete, user-facing sentence.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Bad command line: unknown option, missing argument. Exit code 2.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message) {}
};

// A configuration value or structure is wrong. what() is "file:line: message".
class ConfigError : public Error {
 public:
  ConfigError(std::string file, int line, const std::string& message)
      : Error(fmt::format("{}:{}: {}", file, line, message)), file_(std::move(file)), line_(line) {}
  const std::string& File() const { return file_; }
  int Line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// An input file's content is invalid: bad magic, size, checksum, field value.
// what() is "file: field 'name': message".
class DataError : public Error {
 public:
  DataError(std::string file, std::string field, const std::string& message)
      : Error(field.empty() ? fmt::format("{}: {}", file, message)
                            : fmt::format("{}: field '{}': {}", file, field, message)),
        file_(std::move(file)),
        field_(std::move(field)) {}
  const std::string& File() const { return file_; }
  const std::string& Field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

// The operating system refused a file operation. what() names the file and strerror.
class IoError : public Error {
 public:
  IoError(std::string file, const std::string& message)
      : Error(fmt::format("{}: {}", file, message)), file_(std::move(file)) {}
  const std::string& File() const { return file_; }

 private:
  std::string file_;
};

// An OpenCL call failed. what() names the call and the error code (with its symbolic name).
class OpenCLError : public Error {
 public:
  OpenCLError(std::string call, std::int32_t code, const std::string& detail = {});
  const std::string& Call() const { return call_; }
  std::int32_t Code() const { return code_; }

 private:
  std::string call_;
  std::int32_t code_;
};

// A broken internal invariant (a bug of ours, not bad input).
class InternalError : public Error {
 public:
  explicit InternalError(const std::string& message) : Error("internal error: " + message) {}
};

// Throws IoError with strerror(errno) appended.
[[noreturn]] void ThrowErrno(const std::string& file, const std::string& what);

}  // namespace btf

// BTF_CHECK(cond) guards internal invariants; failure is a bug, reported with the location.
#define BTF_CHECK(cond)                                                                                         \
  do {                                                                                                          \
    if (!(cond)) throw ::btf::InternalError(fmt::format("{}:{}: check failed: {}", __FILE__, __LINE__, #cond)); \
  } while (0)

// BTF_CHECK_EQ(a, b) prints both values on failure.
#define BTF_CHECK_EQ(a, b)                                                                                    \
  do {                                                                                                        \
    const auto& btfA_ = (a);                                                                                  \
    const auto& btfB_ = (b);                                                                                  \
    if (!(btfA_ == btfB_))                                                                                    \
      throw ::btf::InternalError(                                                                             \
          fmt::format("{}:{}: check failed: {} == {} ({} vs {})", __FILE__, __LINE__, #a, #b, btfA_, btfB_)); \
  } while (0)
