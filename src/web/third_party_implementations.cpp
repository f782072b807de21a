// The web edition's compiled halves of Debian's header-only libraries. On the desktop they come
// built (libtinygltf, libstb); for WebAssembly they are compiled here, from the same headers, with
// the options the project's own code assumes: tinygltf with no image decoder or writer of its
// own (the loader hands it image/image_decode_web.cpp's), stb's reader, resizer and TrueType.
#define TINYGLTF_IMPLEMENTATION  // its options: web/CMakeLists.txt, for every file alike
#include <tiny_gltf.h>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb_image.h>

#define STB_IMAGE_RESIZE_IMPLEMENTATION
#include <stb_image_resize.h>

#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>
