int,i=
#define f g($g(y
#define g(m)
g(f)
