# The claim-file loader under libFuzzer (clang only):
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DSTABGEOM_BUILD_FUZZ=ON \
#         -DSTABGEOM_BUILD_TESTS=OFF -DSTABGEOM_BUILD_BENCH=OFF -DSTABGEOM_SANITIZE=address,undefined
#   cmake --build build-fuzz --target claim_file_fuzz
#   build-fuzz/fuzz/claim_file_fuzz fuzz/corpus -max_total_time=600
add_executable(claim_file_fuzz claim_file_fuzz.cpp)
target_compile_options(claim_file_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(claim_file_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(claim_file_fuzz PRIVATE stabgeom_proofs stabgeom_warnings)
# Coverage feedback from the code under test (the loader lives in stabgeom_proofs); the
# geometry libraries stay uninstrumented (the target skips region predicates anyway).
target_compile_options(stabgeom_proofs PRIVATE -fsanitize=fuzzer-no-link)
