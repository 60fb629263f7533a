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
# ctest (and gtest's test discovery) run target binaries through qemu-user;
# -L points it at the target's dynamic loader and libraries.
set(CMAKE_CROSSCOMPILING_EMULATOR ${UNO_CROSS_QEMU} -L /usr/${UNO_CROSS_TRIPLE})
