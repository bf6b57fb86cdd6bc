#ifş
#endif
#error AÿB
#if
#endif
int aÿ
#define A "ÿ