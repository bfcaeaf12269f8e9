#pragma once
// Every component's entry point. Each is the main() of its own executable (components/main.cpp)
// and what `swiftlet launch --compose` runs on a thread of the launcher (hosted not null).

#include <string>

namespace swiftlet {

struct Hosted;
using ComponentEntry = int (*)(int argc, char** argv, Hosted* hosted);

int plant_main(int argc, char** argv, Hosted* hosted);
int mocap_main(int argc, char** argv, Hosted* hosted);
int estimator_main(int argc, char** argv, Hosted* hosted);
int guidance_main(int argc, char** argv, Hosted* hosted);
int attitude_main(int argc, char** argv, Hosted* hosted);
int recorder_main(int argc, char** argv, Hosted* hosted);

}  // namespace swiftlet
