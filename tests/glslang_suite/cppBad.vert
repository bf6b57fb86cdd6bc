#define n#0#
#define m #0#
#if m
#endif
#define n()
int n"