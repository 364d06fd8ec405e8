#ifndef DUALQUAT_TEST_REFERENCE_CASES_HPP
#define DUALQUAT_TEST_REFERENCE_CASES_HPP

/// @file
/// @brief The 80-digit reference cases (tests/reference/cases.txt, written by
/// tests/reference/generate.py; format: tests/reference/README.md), read once and checked
/// for shape, for every test file that compares against them.

#include <cstddef>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <dualquat/dual_quaternion.hpp>

#ifndef DUALQUAT_REFERENCE_DIR
#error "DUALQUAT_REFERENCE_DIR (path of tests/reference, a string literal) must be defined"
#endif

namespace dualquat_test::reference {

using real = long double;

struct Case {
    std::size_t lineno = 0;
    std::string line;
    std::string op, prec, cat;
    std::vector<std::string> in;  // exact float / double values, parsed in the precision under test
    std::vector<real> out;        // expected, 20 significant digits
};

struct Arity {
    std::size_t in, out;
};

inline const std::map<std::string, Arity>& arities() {
    static const std::map<std::string, Arity> a = {
        {"from_rotation_translation", {7, 8}},
        {"rotation", {8, 4}},
        {"translation", {8, 3}},
        {"transform_point", {11, 3}},
        {"transform_vector", {11, 3}},
        {"product", {16, 8}},
        {"inverse", {8, 8}},
        {"normalize", {8, 8}},
        {"norm", {8, 2}},
        {"to_matrix", {8, 16}},
        {"from_matrix", {16, 8}},
        {"to_screw", {8, 8}},
        {"from_screw", {8, 8}},
        {"pow", {9, 8}},
        {"log", {8, 8}},
        {"exp", {8, 8}},
        {"seplerp", {17, 8}},
        {"dlb", {17, 8}},
        {"sclerp", {17, 8}},
        {"kenlerp", {18, 8}},
    };
    return a;
}

inline real parse_real(const std::string& s) {
    char* end = nullptr;
    const real v = std::strtold(s.c_str(), &end);
    if (end != s.c_str() + s.size()) {
        throw std::runtime_error("bad number '" + s + "'");
    }
    return v;
}

struct Data {
    std::vector<Case> cases;
    std::string error;  // empty when the file was read completely
};

/// Every case of the file, or the reason it could not be read completely.
inline const Data& data() {
    static const Data d = [] {
        Data r;
        const std::string path = std::string(DUALQUAT_REFERENCE_DIR) + "/cases.txt";
        std::ifstream f(path);
        if (!f) {
            r.error = "cannot open " + path + " (regenerate: python3 tests/reference/generate.py)";
            return r;
        }
        std::string line;
        std::size_t n = 0;
        try {
            while (std::getline(f, line)) {
                ++n;
                if (line.empty() || line[0] == '#') {
                    continue;
                }
                std::istringstream ss(line);
                Case c;
                c.lineno = n;
                c.line = line;
                ss >> c.op >> c.prec >> c.cat;
                std::string tok;
                bool expected = false;
                while (ss >> tok) {
                    if (tok == ":") {
                        expected = true;
                    } else if (expected) {
                        c.out.push_back(parse_real(tok));
                    } else {
                        c.in.push_back(tok);
                    }
                }
                const auto it = arities().find(c.op);
                if (it == arities().end() || (c.prec != "f32" && c.prec != "f64") ||
                    c.in.size() != it->second.in || c.out.size() != it->second.out) {
                    throw std::runtime_error("malformed case");
                }
                r.cases.push_back(std::move(c));
            }
        } catch (const std::exception& e) {
            r.error = path + ":" + std::to_string(n) + ": " + e.what();
        }
        return r;
    }();
    return d;
}

/// An input exactly as written, in the precision under test.
template <class T>
T parse_exact(const std::string& s) {
    char* end = nullptr;
    T v;
    if constexpr (std::is_same_v<T, float>) {
        v = std::strtof(s.c_str(), &end);  // not strtod + cast: no double rounding
    } else {
        v = std::strtod(s.c_str(), &end);
    }
    if (end != s.c_str() + s.size()) {
        throw std::runtime_error("bad input number '" + s + "'");
    }
    return v;
}

/// The dual quaternion of inputs o ... o + 7 (real w, x, y, z, then dual), exactly as written.
template <class T>
dualquat::DualQuaternion<T> dual_quaternion_at(const Case& c, std::size_t o) {
    const auto p = [&](std::size_t k) { return parse_exact<T>(c.in.at(o + k)); };
    return {{p(0), p(1), p(2), p(3)}, {p(4), p(5), p(6), p(7)}};
}

}  // namespace dualquat_test::reference

#endif  // DUALQUAT_TEST_REFERENCE_CASES_HPP
