#include "tribodyn/io/case_reader.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "tribodyn/errors.hpp"
#include "tribodyn/io/printable.hpp"
#include "tribodyn/io/text_file.hpp"
#include "tribodyn/io/text_limits.hpp"

namespace tribodyn::io {

struct CaseReader::Parsed {
    toml::table root;
};

CaseReader::CaseReader(std::string text, std::string source)
    : text_(std::move(text)), source_(std::move(source)), parsed_(std::make_unique<Parsed>()) {
    check_text_limits(text_, source_);
    try {
        parsed_->root = toml::parse(text_, source_);
    } catch (const toml::parse_error& e) {
        std::ostringstream s;
        s << source_ << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
          << printable(e.description());
        throw InputError(s.str());
    }
}

CaseReader::CaseReader(CaseReader&&) noexcept = default;
CaseReader::~CaseReader() = default;

CaseReader CaseReader::from_file(const std::string& path) {
    return CaseReader(read_text_file(path, "case file"), path);
}

CaseReader CaseReader::from_string(const std::string& text, const std::string& source) {
    return CaseReader(text, source);
}

const toml::node* CaseReader::find(const std::string& key) const {
    return parsed_->root.at_path(key).node();
}

bool CaseReader::has(const std::string& key) const { return find(key) != nullptr; }

int CaseReader::line_of(const std::string& key) const {
    std::string k = key;
    while (true) {
        if (const toml::node* n = find(k)) return static_cast<int>(n->source().begin.line);
        const auto dot = k.rfind('.');
        if (dot == std::string::npos) return 0;
        k = k.substr(0, dot);
    }
}

namespace {
std::string node_text(const toml::node& n) {
    std::ostringstream s;
    if (auto v = n.as_string()) s << '"' << printable(v->get()) << '"';
    else if (auto d = n.as_floating_point()) s << d->get();
    else if (auto i = n.as_integer()) s << i->get();
    else if (auto b = n.as_boolean()) s << (b->get() ? "true" : "false");
    else s << "a " << n.type();
    return s.str();
}

const toml::node& default_node(const KeySpec& s, toml::table& holder) {
    holder = toml::parse("v = " + s.default_value);
    return *holder.get("v");
}

/// A stand-in for a value that could not be read, so that reading goes on: the default when there is one,
/// else a value in the key's range (checks that need the real value are skipped: the key has failed).
double stand_in_number(const KeySpec& s) {
    if (!s.default_value.empty()) {
        toml::table holder;
        if (auto v = default_node(s, holder).value<double>()) return *v;
    }
    const auto in_range = [&](double x) {
        return std::isfinite(x) && (s.min_exclusive ? x > s.min : x >= s.min) && (s.max_exclusive ? x < s.max : x <= s.max);
    };
    const bool lo = s.min > -1e299, hi = s.max < 1e299;
    for (double x : {1.0, lo ? s.min : NAN, hi ? s.max : NAN, lo && hi ? 0.5 * (s.min + s.max) : NAN,
                     lo ? s.min + 1.0 : NAN, lo ? 2.0 * s.min : NAN, hi ? s.max - 1.0 : NAN, 0.0})
        if (in_range(x)) return x;
    return lo && hi ? 0.5 * (s.min + s.max) : 0.0;
}

long stand_in_integer(const KeySpec& s) {
    const double x = stand_in_number(s);
    const double lo = s.min > -1e18 ? s.min : -1e18, hi = s.max < 1e18 ? s.max : 1e18;
    return static_cast<long>(std::clamp(std::round(x), std::ceil(lo), std::floor(hi)));
}

std::string stand_in_string(const KeySpec& s) {
    if (!s.default_value.empty()) {
        toml::table holder;
        if (auto v = default_node(s, holder).value<std::string>()) return *v;
    }
    return s.choices.empty() ? std::string() : s.choices.front();
}

/// Every leaf of the document (tables are containers, not keys) as (dotted key, line).
std::vector<std::pair<std::string, int>> leaves(const toml::table& root) {
    std::vector<std::pair<std::string, int>> out;
    std::vector<std::pair<std::string, const toml::table*>> stack{{"", &root}};
    while (!stack.empty()) {
        auto [prefix, t] = stack.back();
        stack.pop_back();
        for (const auto& [k, v] : *t) {
            const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
            if (const toml::table* sub = v.as_table()) stack.push_back({key, sub});
            else out.emplace_back(key, static_cast<int>(v.source().begin.line));
        }
    }
    return out;
}

/// Levenshtein distance (insertions, deletions, substitutions), for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

/// True when `written` looks like a misspelling of `meant`: a few edits, fewer than a third of the key.
bool close_to(const std::string& written, const std::string& meant) {
    const std::size_t d = edit_distance(written, meant);
    return d > 0 && d <= std::max<std::size_t>(2, meant.size() / 6) && 3 * d < meant.size();
}

/// True when `a` is `b` or a key under table `b`, or the other way round.
bool same_or_nested(const std::string& a, const std::string& b) {
    const auto within = [](const std::string& inner, const std::string& outer) {
        return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 && inner[outer.size()] == '.';
    };
    return a == b || within(a, b) || within(b, a);
}

/// True when `text` names `key` as a whole dotted key (not as the start of a longer one).
bool names_key(const std::string& text, const std::string& key) {
    const auto part = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.'; };
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
        const std::size_t end = at + key.size();
        if ((at == 0 || !part(text[at - 1])) && (end == text.size() || !part(text[end]) ||
                                                 (text[end] == '.' && (end + 1 == text.size() || !part(text[end + 1])))))
            return true;
    }
    return false;
}
}  // namespace

bool CaseReader::valid(const std::vector<std::string>& keys) const {
    for (const auto& k : keys)
        for (const auto& f : failed_)
            if (same_or_nested(k, f)) return false;
    return true;
}

void CaseReader::report(const std::string& key, const std::string& message,
                        const std::vector<std::string>& depends_on) const {
    if (!valid({key}) || !valid(depends_on)) return;
    for (const auto& f : failed_)   // a dotted key the message names (single words are too common to tell)
        if (f.find('.') != std::string::npos && names_key(message, f)) return;
    record(key, message);
}

void CaseReader::report_data_problems(const std::string& key, const std::string& problems) const {
    std::istringstream lines(problems);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty()) record(key, line);
    if (problems.empty()) record(key, "the data file is not valid");
}

void CaseReader::record(const std::string& key, const std::string& message) const {
    std::ostringstream s;
    s << source_;
    const int line = line_of(key);
    if (line > 0) s << ":" << line;
    s << ": key '" << key << "': " << message;
    problems_.push_back({line, s.str()});
    set_aside(key);   // the key (or every key of the table) has been dealt with: not also an unknown key
}

void CaseReader::set_aside(const std::string& key) const {
    failed_.insert(key);
    if (const toml::node* n = find(key)) {
        if (const toml::table* t = n->as_table())
            for (const auto& leaf : leaves(*t)) explained_.insert(key + "." + leaf.first);
        else
            explained_.insert(key);
    }
}

void CaseReader::fail(const std::string& key, const std::string& message,
                      const std::vector<std::string>& depends_on) const {
    report(key, message, depends_on);
    throw_problems();
    // Skipped, and nothing recorded: its key was only set aside (covered by no line). Say it, rather than
    // going on with a value known to be wrong.
    throw InputError(source_ + ": key '" + key + "': " + message);
}

void CaseReader::bad_value(const KeySpec& spec, const std::string& message) const {
    if (!failed_.count(spec.key)) record(spec.key, message);  // a value's own problem: never a cascade
    if (spec.kind == KeyKind::Boolean || !spec.choices.empty()) selector_failed_ = true;
}

void CaseReader::throw_problems() const {
    if (problems_.empty()) return;
    std::vector<Problem> sorted = problems_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
        return (a.line == 0 ? INT_MAX : a.line) < (b.line == 0 ? INT_MAX : b.line);
    });
    std::string all;
    for (const auto& p : sorted) all += (all.empty() ? "" : "\n") + p.text;
    throw InputError(all);
}

std::string CaseReader::describe(const KeySpec& s) const {
    std::ostringstream o;
    if (s.kind == KeyKind::Number || s.kind == KeyKind::Integer || s.kind == KeyKind::NumberList) {
        o << (s.kind == KeyKind::Integer ? "an integer" : s.kind == KeyKind::NumberList ? "a list of numbers" : "a number");
        const bool lo = s.min > -1e299, hi = s.max < 1e299;
        if (lo || hi) {
            o << " in " << (lo ? (s.min_exclusive ? "(" : "[") : "(");
            if (lo) o << s.min; else o << "-inf";
            o << ", ";
            if (hi) o << s.max; else o << "inf";
            o << (hi ? (s.max_exclusive ? ")" : "]") : ")");
        }
        if (!s.unit.empty() && s.unit != "-") o << " " << s.unit;
    } else if (s.kind == KeyKind::Boolean) {
        o << "true or false";
    } else {
        o << (s.kind == KeyKind::StringList ? "a list of strings" : "a string");
        if (!s.choices.empty()) {
            o << " from {";
            for (size_t i = 0; i < s.choices.size(); ++i) o << (i ? ", " : "") << '"' << s.choices[i] << '"';
            o << "}";
        }
    }
    o << " (" << s.meaning << ")";
    return o.str();
}


const toml::node* CaseReader::lookup(const KeySpec& s, toml::table& holder) const {
    used_.insert(s.key);
    if (const toml::node* n = find(s.key)) return n;
    if (!s.default_value.empty()) return &default_node(s, holder);
    // A misspelt key: name what the file has instead, the closest unread key. One letter changed in a key
    // of the same length is a sibling (radius_y for radius_x, speed_2 for speed_1), not a misspelling.
    const auto all = leaves(parsed_->root);
    const std::pair<std::string, int>* written = nullptr;
    std::size_t best = 0;
    for (const auto& leaf : all) {
        const std::size_t d = edit_distance(leaf.first, s.key);
        if (used_.count(leaf.first) || explained_.count(leaf.first) || !close_to(leaf.first, s.key) ||
            (d == 1 && leaf.first.size() == s.key.size()))
            continue;
        if (!written || d < best) written = &leaf, best = d;
    }
    if (written) {
        explained_.insert(written->first);  // one mistake, one line: not also an unknown key
        bad_value(s, "missing, but line " + std::to_string(written->second) + " has '" + printable(written->first) +
                         "': did you mean '" + s.key + "'? expected " + describe(s));
    } else {
        bad_value(s, "missing; expected " + describe(s));
    }
    return nullptr;
}

double CaseReader::number(const KeySpec& s) {
    toml::table holder;
    const toml::node* n = lookup(s, holder);
    if (!n) return stand_in_number(s);
    std::optional<double> v = n->value<double>();
    if (!v || n->is_boolean()) {
        bad_value(s, node_text(*n) + " is not a number; expected " + describe(s));
        return stand_in_number(s);
    }
    const double x = *v;
    const bool ok = std::isfinite(x) && (s.min_exclusive ? x > s.min : x >= s.min) &&
                    (s.max_exclusive ? x < s.max : x <= s.max);
    if (!ok) {
        bad_value(s, "value " + node_text(*n) + " is out of range; expected " + describe(s));
        return stand_in_number(s);
    }
    if (std::fpclassify(x) == FP_SUBNORMAL) {  // below 2.2e-308: no physical value, and slow (or endless) to use
        bad_value(s, "value " + node_text(*n) + " is subnormal (below 2.2e-308); expected " + describe(s) +
                         " of physical size (0 if it is meant to vanish)");
        return stand_in_number(s);
    }
    return x;
}

long CaseReader::integer(const KeySpec& s) {
    toml::table holder;
    const toml::node* n = lookup(s, holder);
    if (!n) return stand_in_integer(s);
    if (!n->is_integer()) {
        bad_value(s, node_text(*n) + " is not an integer; expected " + describe(s));
        return stand_in_integer(s);
    }
    const long x = static_cast<long>(n->as_integer()->get());
    if (x < s.min || x > s.max || (s.min_exclusive && x == s.min) || (s.max_exclusive && x == s.max)) {
        bad_value(s, "value " + node_text(*n) + " is out of range; expected " + describe(s));
        return stand_in_integer(s);
    }
    return x;
}

std::string CaseReader::string(const KeySpec& s) {
    toml::table holder;
    const toml::node* n = lookup(s, holder);
    if (!n) return stand_in_string(s);
    if (!n->is_string()) {
        bad_value(s, node_text(*n) + " is not a string; expected " + describe(s));
        return stand_in_string(s);
    }
    const std::string x = n->as_string()->get();
    if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end()) {
        bad_value(s, "value " + node_text(*n) + " is not allowed; expected " + describe(s));
        return stand_in_string(s);
    }
    return x;
}

bool CaseReader::boolean(const KeySpec& s) {
    toml::table holder;
    const toml::node* n = lookup(s, holder);
    if (n && n->is_boolean()) return n->as_boolean()->get();
    if (n) bad_value(s, node_text(*n) + " is not a boolean; expected " + describe(s));
    toml::table d;
    return !s.default_value.empty() && default_node(s, d).value_or(false);
}

std::vector<std::string> CaseReader::string_list(const KeySpec& s) {
    toml::table holder;
    const toml::node* n = lookup(s, holder);
    const std::vector<std::string> stand_in{stand_in_string(s)};
    if (!n) return stand_in;
    const toml::array* a = n->as_array();
    if (!a || a->empty()) {
        bad_value(s, node_text(*n) + " is not a non-empty list; expected " + describe(s));
        return stand_in;
    }
    if (a->size() > max_list_entries) {
        bad_value(s, std::to_string(a->size()) + " entries; expected at most " + std::to_string(max_list_entries));
        return stand_in;
    }
    std::vector<std::string> out;
    for (const auto& e : *a) {
        if (!e.is_string()) {
            bad_value(s, "entry " + node_text(e) + " is not a string; expected " + describe(s));
            return stand_in;
        }
        const std::string x = e.as_string()->get();
        if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end()) {
            bad_value(s, "entry \"" + printable(x) + "\" is not allowed; expected " + describe(s));
            return stand_in;
        }
        if (!s.choices.empty() && std::find(out.begin(), out.end(), x) != out.end()) {  // a choice is made once
            bad_value(s, "entry \"" + printable(x) + "\" is given twice; expected " + describe(s) + ", each at most once");
            return stand_in;
        }
        out.push_back(x);
    }
    return out;
}

std::vector<double> CaseReader::number_list(const KeySpec& s) {
    toml::table holder;
    const toml::node* n = lookup(s, holder);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) {
        bad_value(s, node_text(*n) + " is not a list; expected " + describe(s));
        return {};
    }
    if (a->size() > max_list_entries) {
        bad_value(s, std::to_string(a->size()) + " entries; expected at most " + std::to_string(max_list_entries));
        return {};
    }
    std::vector<double> out;
    for (const auto& e : *a) {
        const std::optional<double> x = e.value<double>();
        if (!x || e.is_boolean()) {
            bad_value(s, "entry " + node_text(e) + " is not a number; expected " + describe(s));
            return {};
        }
        if (!std::isfinite(*x) || *x < s.min || *x > s.max) {
            bad_value(s, "entry " + node_text(e) + " is out of range; expected " + describe(s));
            return {};
        }
        out.push_back(*x);
    }
    return out;
}

void CaseReader::reject_unknown_keys(const std::vector<KeySpec>& schema) const {
    const auto in_schema = [&](const std::string& key) {
        return std::any_of(schema.begin(), schema.end(), [&](const KeySpec& s) { return same_or_nested(s.key, key); });
    };
    for (const auto& [key, line] : leaves(parsed_->root)) {
        if (used_.count(key) || explained_.count(key)) continue;
        // A failed choice changes which keys are read: a key of the study left unread is then no mistake.
        if (selector_failed_ && in_schema(key)) continue;
        std::ostringstream s;
        s << source_ << ":" << line << ": unknown key '" << printable(key) << "' (";
        const std::string* meant = nullptr;   // the closest key the study reads
        for (const auto& k : used_)
            if (close_to(key, k) && (!meant || edit_distance(key, k) < edit_distance(key, *meant))) meant = &k;
        if (meant) s << "did you mean '" << *meant << "'? ";
        s << "misspelt, or not used by this study; see docs/cases.md)";
        problems_.push_back({line, s.str()});
    }
    throw_problems();
}

std::string schema_markdown(const std::vector<KeySpec>& specs) {
    std::ostringstream o;
    o << "| key | meaning | unit | default | allowed |\n|---|---|---|---|---|\n";
    for (const auto& s : specs) {
        std::ostringstream allowed;
        if (s.kind == KeyKind::Number || s.kind == KeyKind::Integer || s.kind == KeyKind::NumberList) {
            const bool lo = s.min > -1e299, hi = s.max < 1e299;
            allowed << (s.kind == KeyKind::Integer ? "integer " : s.kind == KeyKind::NumberList ? "list of numbers " : "number ");
            if (lo || hi) {
                allowed << (lo && !s.min_exclusive ? "[" : "(");
                if (lo) allowed << s.min; else allowed << "-inf";
                allowed << ", ";
                if (hi) allowed << s.max; else allowed << "inf";
                allowed << (hi && !s.max_exclusive ? "]" : ")");
            }
        } else if (s.kind == KeyKind::Boolean) {
            allowed << "true / false";
        } else {
            allowed << (s.kind == KeyKind::StringList ? "list of " : "");
            if (s.choices.empty()) allowed << "string";
            for (size_t i = 0; i < s.choices.size(); ++i) allowed << (i ? ", " : "") << "`" << s.choices[i] << "`";
        }
        o << "| `" << s.key << "` | " << s.meaning << " | " << (s.unit.empty() ? "-" : s.unit) << " | "
          << (s.default_value.empty() ? "**required**" : "`" + s.default_value + "`") << " | "
          << allowed.str() << " |\n";
    }
    return o.str();
}

}  // namespace tribodyn::io
