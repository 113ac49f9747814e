#include "mmm-test.h"
#include "mmm-tir.h"
int main (void) { return mmm_test_finish (); }
