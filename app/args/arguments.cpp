#include "app/args/arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace needlesteer::cli {

std::optional<double> parseNumber(const std::string& text) {
    if (text.empty()) {
        return std::nullopt;
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

Arguments& Arguments::option(const std::string& name, bool takes_value, const std::string& help) {
    specs_[name] = Spec{takes_value, help};
    order_.push_back(name);
    return *this;
}

void Arguments::parse(const std::vector<std::string>& args) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.rfind("--", 0) != 0 || a == "--") {
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2);
        std::optional<std::string> inline_value;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            inline_value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        const auto spec = specs_.find(name);
        if (spec == specs_.end()) {
            std::string known;
            for (const auto& n : order_) {
                known += (known.empty() ? "--" : ", --") + n;
            }
            throw UsageError("unknown option --" + name + "; expected one of: " + known);
        }
        if (!spec->second.takes_value) {
            if (inline_value) {
                throw UsageError("option --" + name + " takes no value");
            }
            values_[name] = "";
            continue;
        }
        if (inline_value) {
            values_[name] = *inline_value;
        } else if (i + 1 < args.size()) {
            values_[name] = args[++i];
        } else {
            throw UsageError("option --" + name + " needs a value");
        }
        repeated_[name].push_back(values_[name]);
    }
}

bool Arguments::has(const std::string& name) const {
    return values_.count(name) != 0;
}

std::optional<std::string> Arguments::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) {
        return std::nullopt;
    }
    return it->second;
}

std::vector<std::string> Arguments::values(const std::string& name) const {
    const auto it = repeated_.find(name);
    return it == repeated_.end() ? std::vector<std::string>{} : it->second;
}

double Arguments::number(const std::string& name, double fallback) const {
    const auto v = value(name);
    if (!v) {
        return fallback;
    }
    const auto n = parseNumber(*v);
    if (!n) {
        throw UsageError("option --" + name + ": '" + *v + "' is not a finite number");
    }
    return *n;
}

double Arguments::number(const std::string& name, double fallback, const ValueRange& range) const {
    const double v = number(name, fallback);
    if (has(name) && !range.contains(v)) {
        throw UsageError("option --" + name + ": " + outOfRange(v, range));
    }
    return v;
}

long Arguments::integer(const std::string& name, long fallback, long min, long max) const {
    const long v = integer(name, fallback);
    if (has(name) && (v < min || v > max)) {
        throw UsageError("option --" + name + ": expected a whole number from " +
                         std::to_string(min) + " to " + std::to_string(max) + ", got " +
                         std::to_string(v));
    }
    return v;
}

long Arguments::integer(const std::string& name, long fallback) const {
    const auto v = value(name);
    if (!v) {
        return fallback;
    }
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || errno != 0 || end != v->c_str() + v->size()) {
        throw UsageError("option --" + name + ": '" + *v + "' is not a whole number");
    }
    return n;
}

std::vector<double> Arguments::numberList(const std::string& name) const {
    std::vector<double> out;
    const auto v = value(name);
    if (!v) {
        return out;
    }
    std::stringstream ss(*v);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const auto n = parseNumber(item);
        if (!n) {
            throw UsageError("option --" + name + ": '" + item +
                             "' is not a finite number (expected a comma-separated list)");
        }
        out.push_back(*n);
    }
    return out;
}

std::string Arguments::help() const {
    std::string out;
    for (const auto& n : order_) {
        const Spec& s = specs_.at(n);
        out += "  --" + n + (s.takes_value ? " VALUE" : "") + "\n      " + s.help + "\n";
    }
    return out;
}

}  // namespace needlesteer::cli
