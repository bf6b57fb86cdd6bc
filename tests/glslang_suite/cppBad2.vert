#define a b(
#define b(x)
b(a)