#pragma once
// A minimal JSON object writer for the benchmark's one-line results (no parsing needed here).
#include <sstream>
#include <string>
#include <vector>

namespace baryviz::bench {

class JsonObject {
public:
    JsonObject& add(const std::string& key, const std::string& value) { return raw(key, quote(value)); }
    JsonObject& add(const std::string& key, const char* value) { return raw(key, quote(value)); }
    JsonObject& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
    JsonObject& add(const std::string& key, long long value) { return raw(key, std::to_string(value)); }
    JsonObject& add(const std::string& key, int value) { return raw(key, std::to_string(value)); }
    JsonObject& add(const std::string& key, double value) {
        std::ostringstream s;
        s.precision(6);
        s << value;
        return raw(key, s.str());
    }
    JsonObject& add(const std::string& key, const std::vector<double>& values) {
        std::string s = "[";
        for (std::size_t i = 0; i < values.size(); ++i) {
            std::ostringstream v;
            v.precision(6);
            v << values[i];
            s += (i ? "," : "") + v.str();
        }
        return raw(key, s + "]");
    }
    JsonObject& add(const std::string& key, const JsonObject& value) { return raw(key, value.str()); }
    std::string str() const { return "{" + body_ + "}"; }

    static std::string quote(const std::string& text) {
        std::string out = "\"";
        for (const char c : text) {
            if (c == '"' || c == '\\') {
                out += '\\';
                out += c;
            } else if (static_cast<unsigned char>(c) < 0x20) {
                out += ' ';
            } else {
                out += c;
            }
        }
        return out + "\"";
    }

private:
    JsonObject& raw(const std::string& key, const std::string& value) {
        body_ += (body_.empty() ? "" : ",") + quote(key) + ":" + value;
        return *this;
    }
    std::string body_;
};

}  // namespace baryviz::bench
