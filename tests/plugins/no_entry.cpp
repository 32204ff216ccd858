// A library that forgot PBS_REGISTER_PLUGIN: the host must say the entry point is missing.
extern "C" __attribute__((visibility("default"))) int pbs_something_else() {
  return 42;
}
