#include <cstdio>
int main() { std::puts("thermosed"); return 0; }
