// ThreadSanitizer reads these at start-up when the binary is built with -fsanitize=thread (it
// is an ordinary unused function otherwise). GDAL, which OpenCV's imgcodecs loads, takes two of
// its own mutexes in both orders on the test's main thread during cv::imwrite/imread; that is
// inside an uninstrumented third-party library, not in Vision Graph code.
extern "C" const char* __tsan_default_suppressions();
extern "C" const char* __tsan_default_suppressions() { return "deadlock:libgdal.so\n"; }
