// Stackless traversal of the 4-wide BVH with the Kay-Kajiya slab test on
// four boxes at once; leaves hold triangles (tri_intersect.glsl) or pieces of
// smooth patches (patch_intersect.glsl).
#ifndef SMOOTHRT_KERNEL_TRAVERSE_GLSL
#define SMOOTHRT_KERNEL_TRAVERSE_GLSL

#include "patch_intersect.glsl"
#include "tri_intersect.glsl"

// The ray as the box test reads it: 1/dir and origin/dir on all four lanes,
// so each slab distance is a four-lane multiply and subtract (C++ would
// otherwise broadcast the six scalars again at every node), and which plane
// of each axis is the near one (1: hi), for K_NODE_PLANE.
struct BoxRay {
  vec4 inv_x;
  vec4 inv_y;
  vec4 inv_z;
  vec4 term_x;
  vec4 term_y;
  vec4 term_z;
  uint near_x;  // 0 when dir.x >= 0 (lo_x is met first), else 1
  uint near_y;
  uint near_z;
};

BoxRay make_box_lanes(IN(Ray) r) {
  BoxRay b;
  b.inv_x = vec4(r.inv_dir.x);
  b.inv_y = vec4(r.inv_dir.y);
  b.inv_z = vec4(r.inv_dir.z);
  b.term_x = vec4(r.origin_term.x);
  b.term_y = vec4(r.origin_term.y);
  b.term_z = vec4(r.origin_term.z);
  b.near_x = r.inv_dir.x >= 0.0f ? 0u : 1u;
  b.near_y = r.inv_dir.y >= 0.0f ? 0u : 1u;
  b.near_z = r.inv_dir.z >= 0.0f ? 0u : 1u;
  return b;
}

// Which of the node's children's boxes the ray meets within [0, t_max]: bit
// s for slot s; t_near gets each box's entry distance. The near plane on each
// axis is picked by the direction's sign instead of a min per lane: the same
// distances as min(t_lo, t_hi) (1/dir is never zero, see k_safe_reciprocal),
// one operation fewer. The four-lane operations are the preludes' K_*4 (SSE
// in C++, vector built-ins in GLSL), each exactly what its scalar form
// computes lane by lane.
uint child_hits(IN(BoxRay) r, IN(WideNode) n, float t_max, OUT(vec4) t_near) {
  vec4 near_x = K_MUL_SUB4(K_NODE_PLANE(n, lo_x, hi_x, r.near_x), r.inv_x, r.term_x);
  vec4 far_x = K_MUL_SUB4(K_NODE_PLANE(n, lo_x, hi_x, 1u - r.near_x), r.inv_x, r.term_x);
  vec4 near_y = K_MUL_SUB4(K_NODE_PLANE(n, lo_y, hi_y, r.near_y), r.inv_y, r.term_y);
  vec4 far_y = K_MUL_SUB4(K_NODE_PLANE(n, lo_y, hi_y, 1u - r.near_y), r.inv_y, r.term_y);
  vec4 near_z = K_MUL_SUB4(K_NODE_PLANE(n, lo_z, hi_z, r.near_z), r.inv_z, r.term_z);
  vec4 far_z = K_MUL_SUB4(K_NODE_PLANE(n, lo_z, hi_z, 1u - r.near_z), r.inv_z, r.term_z);
  t_near = K_MAX4(K_MAX4(near_x, near_y), K_MAX4(near_z, vec4(0.0f)));
  vec4 t_far = K_MIN4(K_MIN4(far_x, far_y), K_MIN4(far_z, vec4(t_max)));
  // Unused slots hold boxes from +inf to -inf (bvh_flatten.cpp): never met.
  return K_LE_MASK4(t_near, t_far);
}

// The ray's octant: bit 0 for dir.x < 0, bit 1 for y, bit 2 for z (the
// signs of 1/dir; a zero component counts as positive, see
// k_safe_reciprocal), which are the box test's near-plane choices.
uint ray_octant(IN(BoxRay) b) { return b.near_x | (b.near_y << 1u) | (b.near_z << 2u); }

// The node's near-first child order for an octant: four 2-bit slots, the
// slot to visit first in the low bits. The walk reads it through
// K_OCTANT_ORDER: in C++ one byte's load (the words are little-endian, so
// octant o's byte is byte o from order_lo).
uint octant_order(IN(WideNode) n, uint octant) {
  uint word = octant < 4u ? n.order_lo : n.order_hi;
  return (word >> (8u * (octant & 3u))) & 255u;
}

// Slot hits (bit s: slot s) as position hits (bit p: the p-th slot of `order`).
// The walk calls it through K_ORDERED_HITS: in C++ a 4 KB table of this
// function's values (twelve shifts and masks were a sixth of a ray's
// instructions), in GLSL the function itself.
uint ordered_hits(uint slot_hits, uint order) {
  return ((slot_hits >> (order & 3u)) & 1u) | (((slot_hits >> ((order >> 2u) & 3u)) & 1u) << 1u) |
         (((slot_hits >> ((order >> 4u) & 3u)) & 1u) << 2u) |
         (((slot_hits >> ((order >> 6u) & 3u)) & 1u) << 3u);
}

// The positions that come after the one holding `slot` in `order` (through
// K_POSITIONS_AFTER: a table of these values in C++, as K_ORDERED_HITS).
uint positions_after(uint order, uint slot) {
  uint position = ((order & 3u) == slot) ? 0u
                  : (((order >> 2u) & 3u) == slot) ? 1u
                  : (((order >> 4u) & 3u) == slot) ? 2u : 3u;
  return (30u << position) & 15u;
}


// Makes w a walk of dir from origin over (0, t_max), ready to start. Set in
// place, field by field: in C++ a WalkState built aside and copied in was
// read back as 8-byte words over the 4-byte stores just made, a failed
// store-to-load forward on every camera ray.
void reset_walk(INOUT(WalkState) w, IN(vec3) origin, IN(vec3) dir, float t_max) {
  w.origin = origin;
  w.done_above = 0u;
  w.dir = dir;
  w.next_node = 0u;
  w.hit_t = t_max;
  w.hit_prim = kNoPrim;
  w.hit_u = 0.0f;
  w.hit_v = 0.0f;
}

WalkState begin_walk(IN(vec3) origin, IN(vec3) dir, float t_max) {
  WalkState w;
  reset_walk(w, origin, dir, t_max);
  return w;
}

Hit walk_hit(IN(WalkState) w) {
  Hit h;
  h.t = w.hit_t;
  h.prim = w.hit_prim;
  h.u = w.hit_u;
  h.v = w.hit_v;
  return h;
}

// Goes on with the walk. At a node, the children whose boxes the ray meets
// (nearest hit so far as the far limit) are taken in the node's near-first
// order for the ray's octant; the first of them is entered, or, for a leaf,
// its triangles are tested and the node goes on after that slot. When no
// child is left, the walk backs up to the parent, which goes on after the
// slot it came from and tests its boxes again: children it had not reached
// yet may have dropped out since, as the hit came nearer. The order is fixed
// per octant, so "after this slot" is all the walk needs to remember: no
// stack, no per-level trail, and the walk can stop after any node, its whole
// position one word (WalkState::next_node, node | resume slot).
//
// In C++ (K_KEEP_NODE), going on after a leaf does not read the node again:
// its children still to visit and their entry distances are kept, and a
// child whose entry is now beyond the nearest hit drops out. That is exactly
// the set a fresh test of the boxes would give (entry <= min(exit, t_old) and
// entry <= t is entry <= min(exit, t) for t <= t_old), so a walk stopped by
// its budget and resumed from next_node alone makes the same choices; and so
// does GLSL, which reads the node again (K_KEEP_NODE false: llvmpipe runs
// both sides of the `if` and so reads it anyway, and the kept node was twelve
// values live across the loops, a twentieth of a depth pixel's instructions).
//
// In C++ (K_GUESS_FIRST) the child in the first position of the node's order,
// the one entered whenever its box is hit, is loaded with the node, before
// its boxes are tested, and taken behind a branch rather than a data
// dependency: the core predicts that branch and goes on to read that child's
// node while the box test of this one is still in flight, where the slot
// picked from the test's result put the box test, the hit table and the
// slot's shift on the walk's chain of loads (3-5 % of a depth render).
//
// Without K_BUDGETED (a C++ render with no loop budget) the walk runs to its
// end and the budget tests compile away (3 % of a CPU depth render).
//
// Each node visited and each triangle tested costs one unit of `budget_left`,
// a patch piece kSubPatchCost; the walk stops when it is spent (a leaf is
// finished first, so by at most kMaxLeafSize * kSubPatchCost more). With
// any_hit the first intersection ends the walk.
//
// Written as two loops (Aila & Laine 2009, "while-while"): the inner one
// walks nodes until the next hit leaf, the outer one tests that leaf's
// triangles. In SIMD execution (llvmpipe runs 8 rays a vector) the rays'
// triangle tests then run together instead of each node step paying for a
// neighbour's leaf.
//
// The walk's loops test their condition at their end. llvmpipe leaves a loop
// only at the end of an iteration with every lane masked off, and a
// condition tested at the top masks the last lanes off at the top of one
// more iteration, which then runs its whole body under an empty mask: for
// the outer loop one more inner walk and leaf test per ray, for the leaf
// loop one more triangle test per leaf. (A loop body still runs once when a
// vector enters it with no lane active: kStepCost, render_pixel.glsl.)
void walk_bvh(KCTX_DECL INOUT(WalkState) w, bool any_hit, INOUT(int) budget_left) {
  Ray r = make_box_ray(w.origin, w.dir);
  BoxRay box_ray = make_box_lanes(r);
  bool framed = false;  // whether r has its sheared frame (add_ray_frame) yet
  int budget = budget_left;  // a local: C++ would store through the reference every step
  Hit hit = walk_hit(w);
  uint octant = ray_octant(box_ray);
  uint at = FRAME.node_count == 0u ? kWalkDone : w.next_node;
  // The node last read: its index, child order, children's entry distances
  // and the positions still to visit.
  uint cached = kWalkDone;
  uvec4 children = uvec4(0u);
  uint up = kNoParent;
  uint order = 0u;
  vec4 t_near = vec4(0.0f);
  uint todo = 0u;
  uint done_above = w.done_above;
  uint first_child = 0u;  // K_GUESS_FIRST: the child in position 0 of the node last read
  if (at != kWalkDone && (!K_BUDGETED || budget > 0)) do {
    uint leaf = 0u;  // child word of the next hit leaf; 0: none
    do {
      budget = budget - 1;
      uint node_index = at & kWalkNodeMask;
      if (K_KEEP_NODE && node_index == cached) {
        todo = todo & K_ORDERED_HITS(K_LE_MASK4(t_near, vec4(hit.t)), order);
      } else {
        BUFFER_REF(WideNode) node = NODE(node_index);
        children = node.child;
        up = node.up;
        cached = node_index;
        order = K_OCTANT_ORDER(node, octant);
        if (K_GUESS_FIRST) {
          first_child = K_CHILD(children, node_index, order & 3u);
        }
        todo = K_ORDERED_HITS(child_hits(box_ray, node, hit.t, t_near), order);
        uint resume = at >> kWalkResumeShift;
        if (resume != 0u) {
          todo = todo & K_POSITIONS_AFTER(order, resume - 1u);
        }
      }
      if (todo == 0u) {
        // Back up, past every ancestor already known to have no child left:
        // only its link up is read. (Tested at the top: usually no lane has
        // such an ancestor, and the body is one texel fetch.)
        uint link = up;
        while (link != kNoParent && (done_above & 1u) != 0u) {
          done_above = done_above >> 1u;
          link = NODE_UP(link >> kUpParentShift);
        }
        done_above = done_above >> 1u;
        at = link == kNoParent ? kWalkDone
                               : ((link >> kUpParentShift) | (((link & 3u) + 1u) << kWalkResumeShift));
        continue;
      }
      uint position = K_LOWEST_BIT(todo);
      todo = todo & (todo - 1u);  // clears that lowest bit
      uint slot = (order >> (2u * position)) & 3u;
      uint child = 0u;
      if (K_GUESS_FIRST && K_LIKELY(position == 0u)) {
        child = first_child;
      } else {
        child = K_CHILD(children, node_index, slot);
      }
      if (is_leaf_child(child)) {
        leaf = child;
        at = node_index | ((slot + 1u) << kWalkResumeShift);
        break;
      }
      // Whether this node will have anything left once the child's subtree
      // is done; the top bit, 32 levels up, is forgotten, and an ancestor
      // whose bit is clear is read and tested again (which is always right).
      done_above = (done_above << 1u) | (todo == 0u ? 1u : 0u);
      at = child;
    } while (at != kWalkDone && (!K_BUDGETED || budget > 0));
    uint count = leaf == 0u ? 0u : leaf_count(leaf);
    uint first = leaf_first(leaf);
    bool pieces = is_sub_patch_leaf(leaf);
    budget = budget - int(count) * (pieces ? kSubPatchCost : 1);
    if (count != 0u && !framed) {
      add_ray_frame(r);
      framed = true;
    }
    // K_HAS_*: constants, so a scene of one kind compiles the other's test
    // away (llvmpipe would run it under an empty mask). A pieces' leaf holds
    // one piece (scene_builder.cpp), so it is tested without a loop.
    if (K_HAS_SUB_PATCHES && pieces) {
      if (count != 0u && intersect_sub_patch(KCTX r, first, hit) && any_hit) {
        at = kWalkDone;
      }
    } else if (K_HAS_TRIANGLES && !pieces && count != 0u) {
      uint k = 0u;
      do {
        if (intersect_triangle(r, TRI_GEOM(first + k), first + k, hit) && any_hit) {
          at = kWalkDone;
          break;
        }
        k = k + 1u;
      } while (k < count);
    }
  } while (at != kWalkDone && (!K_BUDGETED || budget > 0));
  budget_left = budget;
  w.next_node = at;
  w.done_above = done_above;
  w.hit_t = hit.t;
  w.hit_prim = hit.prim;
  w.hit_u = hit.u;
  w.hit_v = hit.v;
}

// Whether the walk has ended (walk_bvh sets kWalkDone at once for a scene
// without nodes).
bool walk_over(IN(WalkState) w) { return w.next_node == kWalkDone; }

// A whole walk at once, for tests and tools that trace single rays.
Hit trace_ray(KCTX_DECL IN(Ray) r, float t_max, bool any_hit) {
  WalkState w = begin_walk(r.origin, r.dir, t_max);
  int budget = 2147483647;
  walk_bvh(KCTX w, any_hit, budget);
  return walk_hit(w);
}

// Closest hit in (0, t_max).
Hit trace_closest(KCTX_DECL IN(Ray) r, float t_max) {
  return trace_ray(KCTX r, t_max, false);
}

// Any hit in (0, t_max): shadow rays stop at the first blocker.
bool trace_any(KCTX_DECL IN(Ray) r, float t_max) {
  return trace_ray(KCTX r, t_max, true).prim != kNoPrim;
}

#endif
