// Prints the scene glff-diff --random generates for a seed: print_random_scene SEED > seed.scene
#include "random_scene.h"
#include <cstdio>
#include <cstdlib>
int main(int argc, char** argv) { std::fputs(glff::conformance::randomScene(std::atoi(argv[1])).c_str(), stdout); }
