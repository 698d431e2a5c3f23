/* preloaded under LeakSanitizer (scripts/sanitizer-tests.sh): dlclose does nothing, so that a driver a library
   loaded and unloaded (Mesa's EGL and DRI drivers) stays mapped and LeakSanitizer still sees the memory it points
   to from its data, instead of reporting it as lost */
int dlclose(void* handle);
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
