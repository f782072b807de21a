#include "app/cli.h"

int main(int argc, char** argv) { return phong::runCli(argc, argv); }
