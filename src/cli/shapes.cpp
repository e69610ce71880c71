// `baryviz shapes`: the built-in shapes and their parameters.
#include "args.hpp"
#include "commands.hpp"

#include "baryviz/mesh/shapes.hpp"

#include <iostream>

namespace baryviz::cli {

int run_shapes(int argc, char** argv) {
    ArgParser p("shapes", "", "Lists the built-in shapes that every command taking a mesh accepts as --shape NAME[:params].");
    if (!p.parse(argc, argv)) return 0;
    std::cout << "Built-in shapes (--shape NAME[:p1,p2,...]; parameters are optional from the right):\n";
    for (const auto& s : shape_catalog()) {
        std::cout << "\n  " << s.synopsis() << "\n      " << s.description << (s.closed ? " [closed]" : " [open]") << "\n";
        for (const auto& param : s.parameters) {
            std::cout << "      " << param.name << ": " << param.help << "; " << (param.integer ? "integer" : "number")
                      << " in [" << param.min_value << ", " << param.max_value << "], default " << param.default_value
                      << "\n";
        }
    }
    std::cout << "\nexample: baryviz info --shape torus:2,0.5\n";
    return 0;
}

}  // namespace baryviz::cli
