# glassbench_warnings: the warning flags every glassbench target builds with.
add_library(glassbench_warnings INTERFACE)
target_compile_options(glassbench_warnings INTERFACE -Wall -Wextra -Wpedantic)
