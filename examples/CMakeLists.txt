add_executable(roll_on_classic roll_on_classic.cpp)
target_link_libraries(roll_on_classic PRIVATE brio::brio)
brio_enable_warnings(roll_on_classic)

add_executable(train_plane train_plane.cpp)
target_link_libraries(train_plane PRIVATE qcon::qcon)
brio_enable_warnings(train_plane)
