#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/input_error.h"
#include "core/common/value_range.h"

namespace needlesteer::cli {

// A usage error: the message says what was wrong and what was expected. Commands turn it
// into exit status 2 with the message on stderr.
class UsageError : public InputError {
  public:
    using InputError::InputError;
};

// A small declarative parser for `command POSITIONAL... --flag --option VALUE`.
class Arguments {
  public:
    // Declares an option; `takes_value` options read the next argument (or `--name=value`).
    Arguments& option(const std::string& name, bool takes_value, const std::string& help);

    // Parses `args` (without the command name). Throws UsageError on an unknown option or a
    // missing value.
    void parse(const std::vector<std::string>& args);

    bool has(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;  // the last one given
    // Every value of an option given more than once, in order.
    std::vector<std::string> values(const std::string& name) const;
    const std::vector<std::string>& positional() const { return positional_; }

    // Typed accessors: throw UsageError naming the option and the expected form.
    double number(const std::string& name, double fallback) const;
    // Within `range` as well (the fallback is not checked): "option --fps: expected a number
    // in [0.1, 1000], got 1e-300".
    double number(const std::string& name, double fallback, const ValueRange& range) const;
    long integer(const std::string& name, long fallback) const;
    long integer(const std::string& name, long fallback, long min, long max) const;
    std::vector<double> numberList(const std::string& name) const;  // "a,b,c"

    std::string help() const;  // one line per declared option

  private:
    struct Spec {
        bool takes_value = false;
        std::string help;
    };
    std::map<std::string, Spec> specs_;
    std::vector<std::string> order_;
    std::map<std::string, std::string> values_;
    std::map<std::string, std::vector<std::string>> repeated_;
    std::vector<std::string> positional_;
};

// Parses a whole string as a finite double; nullopt otherwise.
std::optional<double> parseNumber(const std::string& text);

}  // namespace needlesteer::cli
