// Test fixture: a loadable shared library that is not a shipnav plugin (no entry points), for the loader's
// "missing symbol" error.
extern "C" __attribute__((visibility("default"))) int not_a_shipnav_plugin(void) { return 42; }
