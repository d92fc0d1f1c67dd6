# The C++ motion tool (retarget_anim.cpp: assimp in, BVH out) against a built libtransmomo,
# and its check on two formats:
#   make -C tools/cpp check
ROOT   ?= $(abspath ../..)
LIBDIR ?= $(ROOT)/target/release
CXX    ?= c++
CXXFLAGS ?= -O2 -g
WARN    = -Wall -Wextra -Werror -pedantic -std=c++17
BUILD  ?= $(ROOT)/target/cpp
MODELS ?= /usr/share/assimp/models/BVH

.PHONY: all lib check clean
all: $(BUILD)/retarget_anim

lib:
	cd $(ROOT) && cargo build --release -p transmomo-ffi

$(LIBDIR)/libtransmomo.a: lib

$(BUILD)/retarget_anim: retarget_anim.cpp $(ROOT)/include/transmomo.hpp $(ROOT)/include/transmomo.h $(LIBDIR)/libtransmomo.a
	mkdir -p $(BUILD)
	$(CXX) $(WARN) $(CXXFLAGS) -I$(ROOT)/include retarget_anim.cpp $(LIBDIR)/libtransmomo.a -lassimp -lpthread -ldl -lm -o $@

# A CMU take (BVH) onto the boxer's rig of another BVH (its own names, through a mapping
# file), then another take converted by assimp to glTF 2 (binary): each BVH read back and
# checked. (assimp 5.2's Collada export does not read back: "Unable to resolve library
# reference".)
check: all
	cd $(ROOT) && $(BUILD)/retarget_anim --source $(MODELS)/01_01.bvh --target $(MODELS)/Boxing_Toes.bvh \
	  --target-map tools/cpp/boxing.map --yaw 30 --max-frames 240 --out $(BUILD)/cmu_on_boxer.bvh --check
	assimp export $(MODELS)/01_03.bvh $(BUILD)/01_03.glb -f glb2 > /dev/null
	cd $(ROOT) && $(BUILD)/retarget_anim --source $(BUILD)/01_03.glb --target $(MODELS)/Boxing_Toes.bvh \
	  --target-map tools/cpp/boxing.map --yaw -45 --max-frames 240 --out $(BUILD)/gltf_on_boxer.bvh --check

clean:
	rm -rf $(BUILD)
