#pragma once
// A small, strict command-line parser shared by every subcommand.
//
// Each subcommand declares its options with a help line; `--help` prints them all, an unknown
// flag, a missing value or a malformed number throws InputError (one line, exit status 2).
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace baryviz::cli {

class ArgParser {
public:
    ArgParser(std::string command, std::string synopsis, std::string description);

    // An option taking a value: `--size 512x512` or `--size=512x512`. An empty default means
    // "no default" (has() is false until given). Options may repeat; get() returns the last.
    ArgParser& option(const std::string& name, const std::string& value_name, const std::string& help,
                      const std::string& default_value = "");
    // A boolean switch: `--wireframe`.
    ArgParser& flag(const std::string& name, const std::string& help);
    // Positional arguments, in order; `required` ones must be present.
    ArgParser& positional(const std::string& name, const std::string& help, bool required = true);

    // Parses argv (argv[0] is the subcommand's name). Returns false when --help was asked for and
    // the help text has been printed; the caller should then exit 0.
    bool parse(int argc, char** argv);

    bool has(const std::string& name) const;
    std::string get(const std::string& name) const;  // value or default; throws if neither
    std::vector<std::string> get_all(const std::string& name) const;
    long long get_int(const std::string& name, long long min_value, long long max_value) const;
    double get_double(const std::string& name) const;
    // The positional of that name, or nullopt when an optional one was not given.
    std::optional<std::string> positional_value(const std::string& name) const;

    std::string help_text() const;

private:
    struct Spec {
        std::string name, value_name, help, default_value;
        bool takes_value = false;
    };
    struct PositionalSpec {
        std::string name, help;
        bool required = true;
    };
    const Spec& spec(const std::string& name) const;

    std::string command_, synopsis_, description_;
    std::vector<Spec> specs_;
    std::vector<PositionalSpec> positional_specs_;
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positionals_;
};

// A command line split at whitespace (no quoting: the commands baryviz prints need none).
std::vector<std::string> split_words(const std::string& text);
// The value of the last `name VALUE` or `name=VALUE` in `words`, or nullopt.
std::optional<std::string> option_value(const std::vector<std::string>& words, const std::string& name);

// Parses "WxH" with both sides in [1, max_side]; throws InputError naming the flag otherwise.
std::pair<int, int> parse_size(const std::string& flag, const std::string& text, int max_side);
// Parses a whole decimal integer or throws InputError naming the flag.
long long parse_integer(const std::string& flag, const std::string& text);
// Parses a finite floating-point number or throws InputError naming the flag.
double parse_number(const std::string& flag, const std::string& text);

}  // namespace baryviz::cli
