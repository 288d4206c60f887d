#pragma once
// A study's results as named arrays over named dimensions, with units: the one layout both front ends
// write (the Python binding turns it into an xarray Dataset, tribodyn-run into NetCDF), so the variable
// names, dimensions and units are defined once, next to the study.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace tribodyn::studies {

enum class ArrayType { Double, Int64, Bool, String };

/// One variable: row-major values over `dims` (sizes from the ResultSet's dimensions).
struct ResultArray {
    std::string name;
    std::vector<std::string> dims;
    ArrayType type = ArrayType::Double;
    std::vector<double> values;        ///< Double
    std::vector<long long> integers;   ///< Int64 and Bool (0 / 1)
    std::vector<std::string> strings;  ///< String
    std::string units, long_name;      ///< empty: attribute not written
};

struct ResultAttribute {
    std::string name;
    ArrayType type = ArrayType::String;  ///< String, Double or Int64
    std::string text;
    double number = 0.0;
    long long integer = 0;
};

class ResultSet {
public:
    void dimension(const std::string& name, std::size_t size);
    std::size_t size_of(const std::string& dim) const;  ///< std::logic_error if undefined
    ResultArray& add(const std::string& name, std::vector<std::string> dims, std::vector<double> values,
                     const std::string& units, const std::string& long_name);
    ResultArray& add_integers(const std::string& name, std::vector<std::string> dims, std::vector<long long> values,
                              const std::string& units, const std::string& long_name);
    ResultArray& add_flags(const std::string& name, std::vector<std::string> dims, std::vector<long long> values,
                           const std::string& long_name);
    ResultArray& add_strings(const std::string& name, const std::string& dim, std::vector<std::string> values);
    void attribute(const std::string& name, const std::string& text);
    void attribute(const std::string& name, const char* text) { attribute(name, std::string(text)); }
    void attribute(const std::string& name, double number);
    void attribute_integer(const std::string& name, long long integer);

    const std::vector<std::pair<std::string, std::size_t>>& dimensions() const { return dims_; }
    const std::vector<ResultArray>& arrays() const { return arrays_; }
    const std::vector<ResultAttribute>& attributes() const { return attrs_; }

private:
    ResultArray& push(ResultArray a, std::size_t count);  ///< checks the size against the dims
    std::vector<std::pair<std::string, std::size_t>> dims_;
    std::vector<ResultArray> arrays_;
    std::vector<ResultAttribute> attrs_;
};

/// The global attributes every study's results carry, under the same names (docs/results.md; CF globals where
/// they fit): `study`, `title` (CF), `case` (the case text as run), `case_source` (the file it came from),
/// `tribodyn_version`, and `source` (CF: how the data were made, "tribodyn <version> (<front end>)").
void add_case_attributes(ResultSet& s, const std::string& study, const std::string& title, const std::string& case_text,
                         const std::string& case_source, const std::string& producer);

}  // namespace tribodyn::studies
