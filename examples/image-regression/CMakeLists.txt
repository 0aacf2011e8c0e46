# A project of its own, built against an installed granmovie:
#   cmake -S examples/image-regression -B build-example -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-example
#   ctest --test-dir build-example      # the suite, through granmovie_add_image_regression
# (PREFIX is where `cmake --install` put granmovie; /usr for the Debian package.)
cmake_minimum_required(VERSION 3.25)
project(image_regression LANGUAGES CXX)

# granmovie::render brings its include folder, the C++20 it needs and its
# library; its own dependencies (OSMesa, libpng, libav) are its business.
find_package(granmovie 0.1 REQUIRED COMPONENTS render)

add_executable(image-regression image_regression.cpp)
target_link_libraries(image-regression PRIVATE granmovie::render)

# Its figures' goldens, checked by ctest: granmovie regress runs suite.toml
# (a report and a JUnit file land in the build tree).
enable_testing()
granmovie_add_image_regression(example.goldens suite.toml)
