#include <cstdio>
int main() { std::puts("slosh: under construction"); return 0; }
