#pragma once
// Radiance's readoct() with its checks, for the renderers: the scene an
// octree holds (a frozen octree's objects, or the scene files it records,
// read again by the recorded names relative to the current directory, as
// rpict does), checked as rpict checks it ("octree stale?": the recorded
// files no longer give the octree's object count, or give a modifier where
// the tree has a surface). One loader for both uses: the renderers' scene
// argument and the octrees `instance` objects name.
#include <string>
#include <vector>

#include "parser/error.h"
#include "parser/octree_file.h"
#include "parser/scene.h"

namespace parser {

struct LoadedOctree {
  Scene scene;  // its meshes loaded (Scene::loadMeshes)
  // The cube (rpict keeps it as the scene's bounds) and the header lines
  // rpict copies into its pictures (all but FORMAT=, "#?RADIANCE" first).
  OctreeCube cube;
  std::vector<std::string> header;
};

// What readOctree() needs to keep for loadOctree(): no tree for a frozen
// octree, the tree for the staleness check of one that records its files.
inline constexpr OctreeReadOptions kLoadReadOptions{.tree = false, .tree_if_recorded = true, .objects = true};

// The scene of an octree already read (with kLoadReadOptions or more), named
// `name` in messages ("scene.oct: recorded scene file a.rad: cannot open",
// "scene.oct: bad object count (...); octree stale?"). Throws SceneError
// (bad or stale content), rad::IoError (a recorded file that cannot be read).
LoadedOctree loadOctree(OctreeFile octree, const std::string& name, const ParseOptions& options);

// The octree an instance names (`file`, found along options.commands.raypath
// from options.commands.cwd, as Radiance's getpath() finds it), read and checked as loadOctree() does;
// every message names the instance first (`where`: "room.rad:4: instance
// 'chair': chair.oct: truncated octree ..."). A file that cannot be found or
// read is a rad::IoError, bad content a SceneError.
Scene loadInstanceOctree(const std::string& file, const Place& where, const ParseOptions& options);

}  // namespace parser
