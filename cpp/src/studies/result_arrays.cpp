#include "tribodyn/studies/result_arrays.hpp"

#include <stdexcept>

#include "tribodyn/version.hpp"

namespace tribodyn::studies {

void ResultSet::dimension(const std::string& name, std::size_t size) {
    for (const auto& d : dims_)
        if (d.first == name) throw std::logic_error("result dimension '" + name + "' defined twice");
    dims_.emplace_back(name, size);
}

std::size_t ResultSet::size_of(const std::string& dim) const {
    for (const auto& d : dims_)
        if (d.first == dim) return d.second;
    throw std::logic_error("result dimension '" + dim + "' is not defined");
}

// A size mismatch is a programming error of the study's result table, not bad input.
ResultArray& ResultSet::push(ResultArray a, std::size_t count) {
    std::size_t n = 1;
    for (const auto& d : a.dims) n *= size_of(d);
    if (n != count)
        throw std::logic_error("result '" + a.name + "' has " + std::to_string(count) + " values, its dimensions " +
                               std::to_string(n));
    arrays_.push_back(std::move(a));
    return arrays_.back();
}

ResultArray& ResultSet::add(const std::string& name, std::vector<std::string> dims, std::vector<double> values,
                            const std::string& units, const std::string& long_name) {
    const std::size_t n = values.size();
    return push({name, std::move(dims), ArrayType::Double, std::move(values), {}, {}, units, long_name}, n);
}

ResultArray& ResultSet::add_integers(const std::string& name, std::vector<std::string> dims,
                                     std::vector<long long> values, const std::string& units,
                                     const std::string& long_name) {
    const std::size_t n = values.size();
    return push({name, std::move(dims), ArrayType::Int64, {}, std::move(values), {}, units, long_name}, n);
}

ResultArray& ResultSet::add_flags(const std::string& name, std::vector<std::string> dims,
                                  std::vector<long long> values, const std::string& long_name) {
    const std::size_t n = values.size();
    return push({name, std::move(dims), ArrayType::Bool, {}, std::move(values), {}, "", long_name}, n);
}

ResultArray& ResultSet::add_strings(const std::string& name, const std::string& dim, std::vector<std::string> values) {
    const std::size_t n = values.size();
    return push({name, {dim}, ArrayType::String, {}, {}, std::move(values), "", ""}, n);
}

void ResultSet::attribute(const std::string& name, const std::string& text) {
    attrs_.push_back({name, ArrayType::String, text});
}

void ResultSet::attribute(const std::string& name, double number) {
    attrs_.push_back({name, ArrayType::Double, "", number});
}

void ResultSet::attribute_integer(const std::string& name, long long integer) {
    attrs_.push_back({name, ArrayType::Int64, "", 0.0, integer});
}

void add_case_attributes(ResultSet& s, const std::string& study, const std::string& title, const std::string& case_text,
                         const std::string& case_source, const std::string& producer) {
    s.attribute("study", study);
    s.attribute("title", title);
    s.attribute("case", case_text);
    s.attribute("case_source", case_source);
    s.attribute("tribodyn_version", tribodyn::version());
    s.attribute("source", "tribodyn " + tribodyn::version() + " (" + producer + ")");
}

}  // namespace tribodyn::studies
