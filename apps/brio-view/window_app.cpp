namespace brio::view { struct ViewSession; struct ViewOptions; int run_window(const ViewSession&, const ViewOptions&) { return 1; } }
