// SPDX-License-Identifier: MIT
// The host build of closed_loop.cpp (the same source): output to stdout, no counter.
#include <cstdint>
#include <cstdio>

extern "C" {
void aug_fw_print(const char* line) {
  std::fputs(line, stdout);
}
std::uint32_t aug_fw_counter() {
  return 0;
}
int aug_closed_loop();
}

int main() {
  return aug_closed_loop();
}
