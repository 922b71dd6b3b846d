add_executable(table1 table1.cpp)
target_link_libraries(table1 PRIVATE rcpack)
