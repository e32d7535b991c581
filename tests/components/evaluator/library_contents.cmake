# The Evaluator's shared library holds the decoder and nothing else (issue 16.1): run as
#   cmake -DLIBRARY=libbtfcut_evaluator.so -DNM=nm -DSTRINGS=strings -P library_contents.cmake
# It fails when encoder code (codeBTF writer, codebook packing, Huffman code lengths), a tool's
# file format, compressor/resampler/PCA code or another tool's OpenCL kernel is inside, when the
# decoder itself is missing (so an empty or wrong file cannot pass), or when anything but the
# public C and C++ API is exported.
foreach(var LIBRARY NM STRINGS)
  if(NOT ${var})
    message(FATAL_ERROR "library_contents.cmake: -D${var}= is required")
  endif()
endforeach()
execute_process(COMMAND ${NM} -C ${LIBRARY} OUTPUT_VARIABLE all RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR all STREQUAL "")
  message(FATAL_ERROR "${NM} -C ${LIBRARY} failed (${rc}) or the library has no symbol table")
endif()
execute_process(COMMAND ${NM} -C -D --defined-only ${LIBRARY} OUTPUT_VARIABLE exported RESULT_VARIABLE rc)
execute_process(COMMAND ${STRINGS} -a ${LIBRARY} OUTPUT_VARIABLE text RESULT_VARIABLE rc2)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "${NM} -D or ${STRINGS} failed on ${LIBRARY}")
endif()

set(failures "")
# Encoder and tool code that must not be linked in (demangled names).
foreach(symbol
    "btf::format::WriteCodeBtf" "btf::format::CodeBtfFileBytes" "btf::format::WriteCheckedHeader"
    "btf::format::PutMaterial" "btf::mlvq::Pack(" "btf::mlvq::HuffmanLengths"
    "btf::format::TexelFileWriter" "btf::format::TexelFileReader" "btf::format::OnionBtfWriter"
    "btf::format::OnionBtfReader" "btf::format::TempBtf" "btf::format::WriteStateBtf" "btf::format::ReadStateBtf"
    "btf::format::WritePcaBtf" "btf::format::ReadPcaBtf" "btf::compress::" "btf::resample::" "btf::pca::"
    "btf::preprocess::" "btf::synth::")
  string(FIND "${all}" "${symbol}" at)
  if(NOT at EQUAL -1)
    string(APPEND failures "  contains ${symbol}\n")
  endif()
endforeach()
# The decoder must be there.
foreach(symbol "btf::format::ReadCodeBtf" "btf::mlvq::Unpack(" "btfcut_evaluate")
  string(FIND "${all}" "${symbol}" at)
  if(at EQUAL -1)
    string(APPEND failures "  lacks ${symbol} (not the Evaluator?)\n")
  endif()
endforeach()
# Embedded OpenCL sources: the Evaluator's and the shared headers only.
foreach(source "compressor/compressor.cl" "compressor/ssim_compare.cl" "resampler/rbf.cl" "pca/pca_decode.cl"
               "geometry/onion_slices_smoke.cl" "common/mlvq_ssim.h")
  string(FIND "${text}" "${source}" at)
  if(NOT at EQUAL -1)
    string(APPEND failures "  embeds ${source}\n")
  endif()
endforeach()
string(FIND "${text}" "evaluator/evaluate_btf.cl" at)
if(at EQUAL -1)
  string(APPEND failures "  does not embed evaluator/evaluate_btf.cl\n")
endif()
# Exported: the C API (btfcut_*) and the C++ API (btf::eval::), nothing of the static libraries.
string(REGEX REPLACE "\n$" "" exported "${exported}")
string(REPLACE "\n" ";" lines "${exported}")
foreach(line IN LISTS lines)
  # A weak instantiation of a standard template (W/V, std:: or libstdc++'s __gnu_cxx::, after a plain
  # return type such as "bool " or "double* ") is the compiler's, shared by ODR with the renderer's own
  # copy, and not ours to hide (an unoptimised build, Sanitize at -O1, leaves many of them).
  if(line MATCHES "^[0-9a-f]+ [VW] ([A-Za-z_ *&]+ )?(std|__gnu_cxx)::")
    continue()
  endif()
  # A sanitizer build (SANITIZED) also exports the sanitizers' weak type descriptors.
  if(SANITIZED AND line MATCHES "^[0-9a-f]+ [VW] ")
    continue()
  endif()
  if(line MATCHES "^[0-9a-f]+ [TDBRVW] (.*)$")
    set(name "${CMAKE_MATCH_1}")
    if(NOT name MATCHES "^btfcut_" AND NOT name MATCHES "btf::eval::" AND NOT name MATCHES "^(_init|_fini|_edata|_end|__bss_start)$")
      string(APPEND failures "  exports ${name}\n")
    endif()
  endif()
endforeach()
if(NOT failures STREQUAL "")
  message(FATAL_ERROR "${LIBRARY} is more than the decoder:\n${failures}")
endif()
message(STATUS "${LIBRARY}: decoder only (no encoder, no other tool's code or kernels)")
