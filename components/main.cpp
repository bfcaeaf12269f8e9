// main() of a component's own executable; SWIFTLET_COMPONENT_ENTRY names its entry point.
#include "components/entries.hpp"

int main(int argc, char** argv) { return swiftlet::SWIFTLET_COMPONENT_ENTRY(argc, argv, nullptr); }
