# fastpow-render: shade.c compiled plainly and with the plugin (the fast
# build once in general and once per bundled scene, specialized to it by
# -fast-specular-scene), linked into one program that renders both ways.
find_package(PNG)
find_program(FASTPOW_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PNG_FOUND)
  message(STATUS "Fastpow: no renderer (needs libpng-dev)")
  return()
endif()
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR})
list(JOIN FASTPOW_CLANG_PLUGIN_FLAGS " " FASTPOW_CLANG_PLUGIN_FLAGS_STR)
set(flags -O2 -I${dir})
# The experiment is the algorithm's images: the cost model, which keeps
# powf in this scalar pixel loop on x86-64 (it does not pay there), is off.
set(fast_flags -mllvm -fast-specular -mllvm -fast-specular-cost-model=false)
set(objs)
fastpow_compile_kernel(OUTPUT ${out}/shade_libm.o SOURCE ${dir}/shade.c PREFIX libm
  FLAGS ${flags} DEPENDS ${dir}/scene_abi.h ${dir}/phong.h)
fastpow_compile_kernel(OUTPUT ${out}/shade_fast.o SOURCE ${dir}/shade.c PREFIX fast
  FLAGS ${flags} ${fast_flags} DEPENDS ${dir}/scene_abi.h)
list(APPEND objs ${out}/shade_libm.o ${out}/shade_fast.o)
set(scenes_inc "")
foreach(scene ball-s10 ball-s60 materials)
  string(REPLACE "-" "_" id ${scene})
  set(file ${dir}/scenes/${scene}.scene)
  set(scene_flags ${flags} ${fast_flags} -mllvm -fast-specular-scene=${file})
  fastpow_compile_kernel(OUTPUT ${out}/shade_${id}.o SOURCE ${dir}/shade.c PREFIX fast_${id}
    FLAGS ${scene_flags} DEPENDS ${dir}/scene_abi.h ${dir}/phong.h ${file})
  # The same compile's remarks: what each call site emits for this scene.
  list(JOIN scene_flags " " scene_flags_str)
  add_custom_command(OUTPUT ${out}/remarks_${id}.txt
    COMMAND ${CMAKE_COMMAND} -E env ${FASTPOW_TOOL_ENV} sh -c "${FASTPOW_CLANG} ${FASTPOW_CLANG_PLUGIN_FLAGS_STR} ${scene_flags_str} '-DKERNEL(n)=n' -Rpass=fastpow -S -o /dev/null ${dir}/shade.c 2> ${out}/remarks_${id}.txt"
    DEPENDS ${dir}/shade.c ${dir}/scene_abi.h ${dir}/phong.h ${file} Fastpow VERBATIM)
  list(APPEND objs ${out}/shade_${id}.o ${out}/remarks_${id}.txt)
  string(APPEND scenes_inc "FASTPOW_SCENE(${id}, \"${scene}.scene\")\n")
endforeach()
file(WRITE ${out}/scenes.inc.tmp "${scenes_inc}")
configure_file(${out}/scenes.inc.tmp ${out}/scenes.inc COPYONLY)

# The deferred pass (deferred.c), plainly and with -fast-specular at the
# defaults (the cost model on), at -O2 and -O2 -march=native; no contraction,
# so that its pow image is the per-pixel render's (which has no FMA at -O2).
set(deferred_inc "")
set(deferred_O2 -O2)
set(deferred_native -O2 -march=native)
foreach(set O2 native)
  set(dflags ${deferred_${set}} -ffp-contract=off -I${dir})
  fastpow_compile_kernel(OUTPUT ${out}/deferred_libm_${set}.o SOURCE ${dir}/deferred.c
    PREFIX libm_${set} FLAGS ${dflags} DEPENDS ${dir}/scene_abi.h ${dir}/phong.h)
  fastpow_compile_kernel(OUTPUT ${out}/deferred_fast_${set}.o SOURCE ${dir}/deferred.c
    PREFIX fast_${set} FLAGS ${dflags} -mllvm -fast-specular DEPENDS ${dir}/scene_abi.h ${dir}/phong.h)
  list(APPEND objs ${out}/deferred_libm_${set}.o ${out}/deferred_fast_${set}.o)
  list(JOIN deferred_${set} " " dflags_str)
  string(APPEND deferred_inc "FASTPOW_DEFERRED(${set}, \"${dflags_str}\")\n")
endforeach()
file(WRITE ${out}/deferred.inc.tmp "${deferred_inc}")
configure_file(${out}/deferred.inc.tmp ${out}/deferred.inc COPYONLY)
set_source_files_properties(${out}/remarks_ball_s10.txt ${out}/remarks_ball_s60.txt
  ${out}/remarks_materials.txt PROPERTIES HEADER_FILE_ONLY TRUE GENERATED TRUE)

add_executable(fastpow-render Render.cpp ${objs})
target_include_directories(fastpow-render PRIVATE ${dir} ${out} ${LLVM_INCLUDE_DIRS})
target_compile_definitions(fastpow-render PRIVATE FASTPOW_REMARKS_DIR="${out}")
llvm_config(fastpow-render USE_SHARED support)
target_link_libraries(fastpow-render PRIVATE PNG::PNG m)

if(FASTPOW_BUILD_TESTS)
  # The paper's two images: rendered both ways, within the paper's
  # per-channel maxima of 3 (S = 10) and 2 (S = 60) levels.
  add_test(NAME render-paper
    COMMAND sh -c "$<TARGET_FILE:fastpow-render> --frames 3 --out ${out}/test ${dir}/scenes/ball-s10.scene ${dir}/scenes/ball-s60.scene ${dir}/scenes/materials.scene > ${out}/test.txt && cat ${out}/test.txt && ${FASTPOW_PYTHON} ${dir}/check_render.py ${out}/test.txt ${out}/test")
endif()
