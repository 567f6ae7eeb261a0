era_add_library(core DEPS Eigen3::Eigen Boost::program_options OpenMP::OpenMP_CXX ZLIB::ZLIB)
