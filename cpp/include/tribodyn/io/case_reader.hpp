#pragma once
// Schema-driven reading of TOML case files. Every key is declared once in a KeySpec table (meaning,
// unit, default, allowed range); the same table validates input and generates docs/cases.md.
// Errors name the file, the line, the key, the value and what was expected. Every problem of a file is
// reported at once: a value that cannot be read is recorded and replaced by a stand-in (its default, or a
// value in its range) so that reading goes on; checks on a failed value are skipped (no cascades); the
// reader's last call, reject_unknown_keys(), throws one InputError listing every problem, a line each.
#include <cstddef>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace toml { inline namespace v3 { class table; class node; } }

namespace tribodyn::io {

/// Entries a list key may have (a choice list: each choice at most once); no case needs more.
inline constexpr std::size_t max_list_entries = 10000;

enum class KeyKind { Number, Integer, String, Boolean, StringList, NumberList };

struct KeySpec {
    std::string key;             ///< dotted path, e.g. "planetary.face_width"
    KeyKind kind;
    std::string unit;            ///< SI unit, "-" for dimensionless
    std::string meaning;
    std::string default_value;   ///< as TOML text; empty = required
    double min = -1e300, max = 1e300;
    bool min_exclusive = false, max_exclusive = false;
    std::vector<std::string> choices;  ///< allowed strings (String, StringList)
};

class CaseReader {
public:
    /// Parses the file; a TOML syntax error becomes InputError "file:line:col: ...".
    static CaseReader from_file(const std::string& path);
    static CaseReader from_string(const std::string& text, const std::string& source_name);
    CaseReader(CaseReader&&) noexcept;
    ~CaseReader();

    const std::string& source_name() const { return source_; }
    const std::string& text() const { return text_; }
    bool has(const std::string& key) const;

    double number(const KeySpec& spec);
    long integer(const KeySpec& spec);
    std::string string(const KeySpec& spec);
    bool boolean(const KeySpec& spec);
    std::vector<std::string> string_list(const KeySpec& spec);
    /// A list of numbers (may be empty), each within the spec's range.
    std::vector<double> number_list(const KeySpec& spec);

    /// Records "file:line: key 'k': message" and goes on reading. Skipped when `key`, one of `depends_on` (a
    /// table stands for every key under it) or a key the message names already failed: a check on a value
    /// that could not be read would only repeat that problem.
    void report(const std::string& key, const std::string& message,
                const std::vector<std::string>& depends_on = {}) const;
    /// Records each problem of a data file that `key` names (an InputError's lines, "data:line: key '...': ...")
    /// as "file:line: key 'k': <that line>", so that a line names both files and both keys; `key` then failed.
    void report_data_problems(const std::string& key, const std::string& problems) const;
    /// report(), then InputError listing every problem so far (a check after which reading cannot go on).
    [[noreturn]] void fail(const std::string& key, const std::string& message,
                           const std::vector<std::string>& depends_on = {}) const;
    /// A key (or table) that another problem's line already covers (e.g. one of two keys that exclude each
    /// other): not read, not unknown, and the checks that need it are skipped.
    void set_aside(const std::string& key) const;
    /// True when none of these keys (or tables) failed: a check that needs their values can run.
    bool valid(const std::vector<std::string>& keys) const;
    /// True while no problem has been recorded (checks that need every value, e.g. a builder's, run only then).
    bool clean() const { return problems_.empty(); }
    /// InputError listing every problem recorded so far (one line each, in the order of their lines), if any.
    void throw_problems() const;
    /// Records every key present in the file that was not read (with did-you-mean the closest key read; when a
    /// key choosing what is read failed, only keys foreign to `schema` are reported), then throw_problems().
    void reject_unknown_keys(const std::vector<KeySpec>& schema = {}) const;

private:
    CaseReader(std::string text, std::string source);
    const toml::node* find(const std::string& key) const;
    /// The key's node, or its default parsed into `holder`; marks the key as used. A missing required key is
    /// recorded (nullptr returned).
    const toml::node* lookup(const KeySpec& spec, toml::table& holder) const;
    /// Records "file:line: key 'k': message" and marks the key failed.
    void record(const std::string& key, const std::string& message) const;
    /// Records the key's problem (once per key) for the getters, which then return a stand-in value.
    void bad_value(const KeySpec& spec, const std::string& message) const;
    int line_of(const std::string& key) const;
    std::string describe(const KeySpec& s) const;

    std::string text_, source_;
    struct Parsed;
    std::unique_ptr<Parsed> parsed_;
    mutable std::set<std::string> used_;
    struct Problem {
        int line;   ///< 0 when the key and its tables are absent (listed last)
        std::string text;
    };
    mutable std::vector<Problem> problems_;
    mutable std::set<std::string> failed_;      ///< keys (or tables) with a problem
    mutable std::set<std::string> explained_;   ///< written keys a "missing, but line N has ..." already names
    mutable bool selector_failed_ = false;      ///< a boolean or a choice failed: what is read may differ
};

/// Markdown table of a schema: key, meaning, unit, default, allowed values.
std::string schema_markdown(const std::vector<KeySpec>& specs);

}  // namespace tribodyn::io
