#ifndef DUALQUAT_TEST_BLEND_CASES_HPP
#define DUALQUAT_TEST_BLEND_CASES_HPP

/// @file
/// @brief The 80-digit reference cases of blend() and mean() (tests/reference/blend_cases.txt,
/// written by tests/reference/generate_blend.py), read once and checked for shape. One case a
/// line: `op prec category n  pose_1(8) ... pose_n(8)  w_1 ... w_n  :  result(8)`.

#include <cstddef>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support/reference_cases.hpp"

namespace dualquat_test::blend_reference {

using real = long double;

struct Case {
    std::size_t lineno = 0;
    std::string op, prec, cat;
    std::size_t n = 0;
    std::vector<std::string> in;  // 8 n pose components, then n weights (exact values)
    std::vector<real> out;        // the expected pose, 20 significant digits
};

struct Data {
    std::vector<Case> cases;
    std::string error;  // empty when the file was read completely
};

inline const Data& data() {
    static const Data d = [] {
        Data r;
        const std::string path = std::string(DUALQUAT_REFERENCE_DIR) + "/blend_cases.txt";
        std::ifstream f(path);
        if (!f) {
            r.error =
                "cannot open " + path + " (regenerate: python3 tests/reference/generate_blend.py)";
            return r;
        }
        std::size_t lineno = 0;
        try {
            for (std::string line; std::getline(f, line);) {
                ++lineno;
                if (line.empty() || line[0] == '#') {
                    continue;
                }
                std::istringstream ss(line);
                Case c;
                c.lineno = lineno;
                ss >> c.op >> c.prec >> c.cat >> c.n;
                std::string tok;
                bool expected = false;
                while (ss >> tok) {
                    if (tok == ":") {
                        expected = true;
                    } else if (expected) {
                        c.out.push_back(reference::parse_real(tok));
                    } else {
                        c.in.push_back(tok);
                    }
                }
                if ((c.op != "blend" && c.op != "mean") || (c.prec != "f32" && c.prec != "f64") ||
                    c.n < 1 || c.n > 8 || c.in.size() != 9 * c.n || c.out.size() != 8) {
                    throw std::runtime_error("malformed case");
                }
                r.cases.push_back(std::move(c));
            }
        } catch (const std::exception& e) {
            r.error = path + ":" + std::to_string(lineno) + ": " + e.what();
        }
        return r;
    }();
    return d;
}

}  // namespace dualquat_test::blend_reference

#endif  // DUALQUAT_TEST_BLEND_CASES_HPP
