#line 8000
#include
#include 123
#include "foo"
#include "foo" garbage
#include "no-eol"