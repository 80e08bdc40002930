// Writes the FASTSIM table (contact/fastsim_table.h): direct FASTSIM at its default grid at
// every node of kFastsimTableAxes. Run at build time by CMake: generate_fastsim_table <file>.
#include <cstdio>
#include <exception>

#include "contact/fastsim.h"
#include "contact/fastsim_table_data.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: generate_fastsim_table <output file>\n");
    return 2;
  }
  try {
    using namespace railsim::contact;
    const Fastsim fastsim;
    save_fastsim_table(build_fastsim_table(fastsim, kFastsimTableAxes), argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate_fastsim_table: %s\n", e.what());
    return 1;
  }
  return 0;
}
