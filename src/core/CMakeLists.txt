era_add_library(core DEPS Eigen3::Eigen Boost::program_options OpenMP::OpenMP_CXX ZLIB::ZLIB)
target_compile_definitions(era_core PRIVATE ERA_VERSION="${PROJECT_VERSION}")
