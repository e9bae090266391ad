# An outside project using an installed MetricFields.
cmake_minimum_required(VERSION 3.16)
project(MetricFieldsConsumer CXX)
find_package(MetricFields REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE MetricFields::Filters)
