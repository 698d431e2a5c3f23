add_executable(roll_on_classic roll_on_classic.cpp)
target_link_libraries(roll_on_classic PRIVATE brio::brio)
brio_enable_warnings(roll_on_classic)
