# What every Debian multiarch cross build shares; the per-target files set
# UNO_CROSS_TRIPLE, UNO_CROSS_PROCESSOR and UNO_CROSS_QEMU and include this.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${UNO_CROSS_PROCESSOR})
set(CMAKE_C_COMPILER ${UNO_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${UNO_CROSS_TRIPLE}-g++)
# Debian installs the target's libraries under /usr/lib/<triple> and its
# headers under /usr/include (shared) and /usr/include/<triple>: searching
# the host's /usr with the target's library architecture finds exactly the
# :arch packages, and never a host library.
set(CMAKE_LIBRARY_ARCHITECTURE ${UNO_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH /usr/${UNO_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_IGNORE_PATH /usr/lib/x86_64-linux-gnu /usr/lib/x86_64-linux-gnu/cmake /usr/include/x86_64-linux-gnu)
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${UNO_CROSS_TRIPLE}/pkgconfig:/usr/share/pkgconfig)
# ctest (and gtest's test discovery) run target binaries through qemu-user.
# -L / : the target's loader and libraries from the multiarch tree
# (/lib/ld-linux-*.so.*, /usr/lib/<triple>: libc6:<arch>, libstdc++6:<arch>,
# installed with the :<arch> -dev packages). Not -L /usr/<triple>: that
# loader is the cross package's (libc6-<arch>-cross, another glibc build)
# while the libraries still come from the multiarch tree, and with ld.so
# and libc from two builds every pthread_create hangs (single-threaded
# programs happen to work).
set(CMAKE_CROSSCOMPILING_EMULATOR ${UNO_CROSS_QEMU} -L /)
