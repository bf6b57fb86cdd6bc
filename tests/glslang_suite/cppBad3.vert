#define f =y(.
#define y(m)
y(f)