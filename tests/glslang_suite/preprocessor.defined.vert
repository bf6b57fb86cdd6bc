#define defined_not_really
#define defined // ERROR: "defined" can't be (un)defined:
