"""The GLSL of ``method="localized"``: each fragment's search along its own reflected ray.

:mod:`pvenvmap.methods.localized` captures the layers and installs this code; the search
itself (linear steps, secant refinement, the bisections at silhouettes, the bounces off the
reflector's own layer and the look behind near objects) is described there and in
docs/design.md.  Layers that are not captured are compiled out (``PVENVMAP_SELF_LAYER``,
``PVENVMAP_BACK_LAYER``).
"""

from __future__ import annotations

from ..geometry.sizing import MAX_CAPTURED_BOXES

BOX_SLOTS = MAX_CAPTURED_BOXES + 1
"""Boxes that bound the search: the scene's (``geometry.sizing.captured_boxes``) and the
reflector's own, where its layer is searched; a slot not used holds an empty box."""

LINEAR_STEPS = 12
"""Linear search steps along each reflected ray."""

BACK_NONE, BACK_OBJECTS, BACK_SKY = 0, 1, 2
"""What the background layer (the scene without the objects near the reflector) holds:
nothing captured (no object is near), the far objects, or the background alone, with any
skybox (every object is near); ``PVENVMAP_BACK_LAYER`` in the search."""

BACK_STEPS = 8
"""Linear search steps through the background layer, from where the ray went hidden."""

RIM_STEPS = 5
"""Bisection steps where a search step leaves the reflector's own layer (grazing its rim)."""

SHARPNESS = 3.0
"""A hit's colour is filtered over 1 / SHARPNESS of a texel (bilinear over a whole texel blurs
each edge; nearest steps it)."""

SECANT_STEPS = 5
"""Secant refinements of a crossing (Illinois rule: the true mirror at 256 px, far, near and
concave, 32.62 / 25.02 / 18.67 dB with plain regula falsi, 32.78 / 26.51 / 18.67 with it, at
the same cost; four steps of it lose 0.2 dB far, three 0.8)."""

ARM_MARGIN = 0.02
"""How far in front of the reflector's own layer (a fraction of the depth) a ray must be
before meeting that layer counts."""

BOUNCES = 4
"""Reflections followed off the reflector's own surface (then black, as the truth does)."""

HIT_TOLERANCE = 0.12
"""A refined crossing is a hit when its gap is under this fraction of its depth (a depth
discontinuity leaves a large gap: the hit is hidden from the centre).  A surface the centre
sees at a grazing angle (a floor far out) has steep, nearest-sampled texels and leaves a gap
of several percent too: 0.04 called those hidden (near 24.1 dB); 0.10 to 0.14 give 24.9 to
25.05 dB, far and the bowl unchanged (docs/accuracy.md)."""

# The samplers are parameters: VTK declares them after //VTK::Light::Dec.
SEARCH_GLSL = f"""
// Every colour the search returns is one bilinear fetch of a layer at a point (or black).
// The quad that searches once per pixel records which layer and where (its hit: see
// HIT_GLSL) instead, so that a map recaptured for its colours alone is read again at the
// same points without searching; the surface's own program fetches at once.
#ifdef PVENVMAP_RECORD_HITS
vec2 pvenvmapHitRecord = vec2(0.0);
vec3 pvenvmapFetch(sampler2D colours, int layer, vec2 uv)
{{
  pvenvmapHitRecord = vec2(1.0 + 2.0 * float(layer) + uv.x, uv.y);
  return vec3(0.0);
}}
vec3 pvenvmapBlack()
{{
  pvenvmapHitRecord = vec2(0.5, 0.0);
  return vec3(0.0);
}}
#else
vec3 pvenvmapFetch(sampler2D colours, int layer, vec2 uv)
{{
  return texture(colours, uv).rgb;
}}
vec3 pvenvmapBlack()
{{
  return vec3(0.0);
}}
#endif
vec3 pvenvmapSharp(sampler2D colours, int layer, vec2 uv)
{{
  // Bilinear filtering over a fraction of a texel only: a hit's colour is the surface's, and
  // a full texel of blur at every edge of the scene is more than the true mirror shows.
  vec2 size = vec2(textureSize(colours, 0));
  vec2 p = uv * size - 0.5;
  vec2 cell = floor(p);
  vec2 f = clamp((p - cell - 0.5) * {SHARPNESS} + 0.5, 0.0, 1.0);
  return pvenvmapFetch(colours, layer, (cell + f + 0.5) / size);
}}
void pvenvmapMeetBox(vec3 lo, vec3 hi, vec3 origin, vec3 inverse, inout float leaves,
                     inout float entersFirst)
{{
  // one box's slab test (geometry/camera_rays.py's ray_box_span); an empty slot (its lower
  // bound above its upper) is met by no ray
  vec3 a = (lo - origin) * inverse, b = (hi - origin) * inverse;
  vec3 enter = min(a, b), leave = max(a, b);
  float enters = max(max(enter.x, enter.y), enter.z);
  float exits = min(min(leave.x, leave.y), leave.z);
  // selects, not a branch: llvmpipe runs a branch's masked code and bookkeeping
  bool met = lo.x <= hi.x && enters <= exits && exits > 0.0;
  leaves = max(leaves, met ? exits : -1.0);
  entersFirst = min(entersFirst, met ? max(enters, 0.0) : 1e30);
}}
float pvenvmapLeaves(vec3 origin, vec3 r, out float entersFirst)
{{
  // Where the ray leaves the last of the boxes that hold everything the captures drew
  // (pvenvmapBoxes, about the capture point) that it meets: beyond it, it meets nothing.
  // -1 where it meets none.  entersFirst: where it enters the first (0 where it starts in
  // one): before it, nothing either.  A direction parallel to a slab: a huge parameter of
  // the right sign, not inf * 0.  (The loop written out box by box cost the search an
  // eighth more on llvmpipe.)
  vec3 inverse = 1.0 / mix(r, vec3(1e-20), equal(r, vec3(0.0)));
  float leaves = -1.0;
  entersFirst = 1e30;
  for (int i = 0; i < {BOX_SLOTS}; ++i)
  {{
    vec3 lo = vec3(pvenvmapBoxes[6 * i], pvenvmapBoxes[6 * i + 2], pvenvmapBoxes[6 * i + 4]);
    vec3 hi = vec3(pvenvmapBoxes[6 * i + 1], pvenvmapBoxes[6 * i + 3], pvenvmapBoxes[6 * i + 5]);
    pvenvmapMeetBox(lo, hi, origin, inverse, leaves, entersFirst);
  }}
  return leaves;
}}
vec3 pvenvmapBeyond(sampler2D colours, sampler2D backColours, vec3 r)
{{
  // What a ray that left everything captured shows: what lies beyond the near objects
  // (the background layer) in its direction, where that layer was captured.
#if PVENVMAP_BACK_LAYER != {BACK_NONE}
  return pvenvmapFetch(backColours, 1, pvenvmapCubeMap(r));
#else
  return pvenvmapFetch(colours, 0, pvenvmapCubeMap(r));
#endif
}}
float pvenvmapGap(sampler2D distances, float near, float far, vec3 x, out vec2 uv)
{{
  // how far x lies beyond the captured surface along its face's axis (< 0: in front)
  float depth = pvenvmapFaceDepthUV(x, uv);
  float stored = pvenvmapEyeDepth(texture(distances, uv).r, near, far);
  if (stored > 1e29) return -1e30;  // nothing captured there: the background
  return depth - stored;
}}
float pvenvmapRefine(sampler2D distances, float near, float far, vec3 origin, vec3 r,
                     float lo, float hi, float gapLo, float gapHi, out float gapMid,
                     out float beyond)
{{
  // Secant steps between a point in front of a layer and one behind it, kept
  // bracketed (regula falsi) with the Illinois rule: an end kept twice running has its
  // gap halved, so that a curved gap does not pin one end while the other creeps.
  vec2 uv;
  float mid = hi;
  gapMid = gapHi;
  float kept = 0.0;  // -1: the front end was kept last, 1: the back end
  for (int k = 0; k < {SECANT_STEPS}; ++k)
  {{
    mid = lo + (hi - lo) * gapLo / (gapLo - gapHi);
    gapMid = pvenvmapGap(distances, near, far, origin + mid * r, uv);
    if (gapMid < 0.0)
    {{
      lo = mid; gapLo = gapMid;
      if (kept > 0.0) gapHi *= 0.5;
      kept = 1.0;
    }}
    else
    {{
      hi = mid; gapHi = gapMid;
      if (kept < 0.0) gapLo *= 0.5;
      kept = -1.0;
    }}
  }}
  beyond = hi;
  return mid;
}}
bool pvenvmapTraceBack(sampler2D distances, sampler2D backColours, sampler2D backDistances,
                       sampler2D shellDistances, vec3 origin, vec3 r, out vec3 colour)
{{
  // The ray has gone behind a near object as the capture point sees it.  While it is
  // also in front of that object's far side (the shell layer) it is inside the object,
  // and meets its hidden side; once it is beyond both, what it meets is in the
  // background layer (the scene without the near objects).
  vec2 uv;
#if PVENVMAP_BACK_LAYER == {BACK_SKY}
  // The layer holds what lies at infinity alone (every object is near: the background,
  // a skybox): nothing to search for in it, only whether the ray is inside a near object.
  for (int i = 0; i < 3; ++i)
  {{
    float s = 0.995 * float(i) / {float(BACK_STEPS)};
    vec3 x = origin + 0.5 * pvenvmapSearch * s / (1.0 - s) * r;
    float shell = pvenvmapGap(shellDistances, pvenvmapShellNear, pvenvmapShellFar, x, uv);
    if (shell > -1e29 && shell < 0.0
        && pvenvmapGap(distances, pvenvmapNear, pvenvmapFar, x, uv) >= 0.0)
    {{
      return false;  // inside a near object: its hidden side
    }}
  }}
  colour = pvenvmapFetch(backColours, 1, pvenvmapCubeMap(r));
  return true;
#else
  float previousT = 0.0;
  float previousGap = pvenvmapGap(backDistances, pvenvmapBackNear, pvenvmapBackFar, origin, uv);
  if (previousGap >= 0.0) return false;
  float entersFirst;
  float leaves = pvenvmapLeaves(origin, r, entersFirst);
  for (int i = 0; i <= {BACK_STEPS}; ++i)
  {{
    if (previousT > leaves) break;  // the last step left all the captures hold
    float s = 0.995 * float(i) / {float(BACK_STEPS)};
    float t = 0.5 * pvenvmapSearch * s / (1.0 - s);
    vec3 x = origin + t * r;
    if (i < 3)
    {{
      // Inside or beyond is settled near the entry; later steps only search.
      float shell = pvenvmapGap(shellDistances, pvenvmapShellNear, pvenvmapShellFar, x, uv);
      if (shell > -1e29 && shell < 0.0
          && pvenvmapGap(distances, pvenvmapNear, pvenvmapFar, x, uv) >= 0.0)
      {{
        return false;  // inside a near object: its hidden side
      }}
    }}
    float gap = pvenvmapGap(backDistances, pvenvmapBackNear, pvenvmapBackFar, x, uv);
    if (gap >= 0.0)
    {{
      float gapMid, beyond;
      float at = pvenvmapRefine(backDistances, pvenvmapBackNear, pvenvmapBackFar, origin, r,
                                previousT, t, previousGap, gap, gapMid, beyond);
      vec3 hit = origin + at * r;
      if (abs(gapMid) > {HIT_TOLERANCE} * length(hit)) return false;
      colour = pvenvmapSharp(backColours, 1, pvenvmapCubeMap(hit));
      return true;
    }}
    previousT = t;
    previousGap = gap;
  }}
  // Beyond the near object and past all the background layer holds: what the ray meets
  // is the background itself, in its own direction.
  colour = pvenvmapFetch(backColours, 1, pvenvmapCubeMap(r));
  return true;
#endif
}}
bool pvenvmapBisect(sampler2D distances, float near, float far, vec3 origin, vec3 r,
                    bool followJump, inout float lo, float hi, inout float gapLo, out float t,
                    out float gap)
{{
  // A crossing of a layer between lo (in front of it) and hi, where a search step passed
  // the layer's silhouette: halve towards where the layer ends (its background) or, with
  // followJump, where its depth jumps away faster than the ray moves.
  vec2 uv;
  t = hi;
  gap = -1e30;
  for (int k = 0; k < {RIM_STEPS}; ++k)
  {{
    float mid = 0.5 * (lo + hi);
    float g = pvenvmapGap(distances, near, far, origin + mid * r, uv);
    if (g >= 0.0) {{ t = mid; gap = g; return true; }}
    if (g < -1e29 || (followJump && g < gapLo - (mid - lo))) {{ hi = mid; }}
    else {{ lo = mid; gapLo = g; }}
  }}
  return false;
}}
vec3 pvenvmapTrace(sampler2D colours, sampler2D distances, sampler2D selfColours,
                   sampler2D selfDistances, sampler2D backColours, vec3 origin, vec3 r,
                   out bool selfHit, out bool hidden, out vec3 hitPoint, out vec3 hitNormal)
{{
  vec2 uv;
  selfHit = false;
  hidden = false;
  // Most of a mirror's sky is a ray that meets no box of what the captures hold: it meets
  // nothing, and is not searched.  Nor is a ray searched before the first box it meets (the
  // reflector's own is one where its layer is searched: its rays start in it).  It is
  // searched on beyond the last, as before the boxes: stopped there, a ray that stepped
  // past a thin object (a 0.5 cube between two steps) showed the layer behind the near
  // objects instead of the scene's colour in its direction (115 cubes round a mirror:
  // 11.9 % of the pixels wrong against 7.7 %).
  float entersFirst;
  float leaves = pvenvmapLeaves(origin, r, entersFirst);
  if (leaves <= 0.0) return pvenvmapBeyond(colours, backColours, r);
  float previousT = entersFirst;
  float previousGap = pvenvmapGap(distances, pvenvmapNear, pvenvmapFar,
                                  origin + entersFirst * r, uv);
  if (previousGap >= 0.0 && entersFirst > 0.0)
  {{
    // Already behind a captured surface where it enters: it passed behind a near object
    // (as the capture point sees it) on its way there.
    hidden = true;
    hitPoint = origin + entersFirst * r;
    return pvenvmapFetch(colours, 0, pvenvmapCubeMap(hitPoint));
  }}
  // The reflector's own surface, captured as a second layer (its positions
  // and normals) when it is concave.  A ray that starts behind that layer
  // (the outside of a bowl, seen from its centre) only meets it once it has
  // come out in front.
#if PVENVMAP_SELF_LAYER == 1
  float previousSelf = pvenvmapGap(selfDistances, pvenvmapSelfNear, pvenvmapSelfFar, origin, uv);
  // "In front" must be clearly so: on the reflector's own surface the
  // nearest-sampled layer is as likely a texel in front as behind.
  bool selfArmed = previousSelf > -1e29 && previousSelf < -{ARM_MARGIN} * length(origin);
#else
  float previousSelf = -1e30;
#endif
  int crossed = 0;  // 1: the environment, 2: the reflector itself
  bool jumped = false, leftSelf = false;
  float jumpLo = 0.0, jumpHi = 0.0, jumpGap = 0.0, rimLo = 0.0, rimHi = 0.0, rimGap = 0.0;
  float t = 0.0, gap = 0.0;
  if (previousGap < 0.0)
  {{
    // The loop only brackets the crossing; refinement follows it, so that
    // each step stays one or two lookups.
    for (int i = 1; i <= {LINEAR_STEPS}; ++i)
    {{
      float s = 0.995 * float(i) / {float(LINEAR_STEPS)};
      t = entersFirst + pvenvmapSearch * s / (1.0 - s);
#if PVENVMAP_SELF_LAYER == 1
      {{
        gap = pvenvmapGap(selfDistances, pvenvmapSelfNear, pvenvmapSelfFar, origin + t * r, uv);
        if (selfArmed && gap >= 0.0) {{ crossed = 2; break; }}
        if (selfArmed && !leftSelf && gap < -1e29 && previousSelf > -1e29)
        {{
          // The step left the layer's silhouette (the rim of a bowl): a ray that grazes
          // it may have met it just before.  Looked into after the loop.
          leftSelf = true;
          rimLo = previousT;
          rimHi = t;
          rimGap = previousSelf;
        }}
        selfArmed = selfArmed || (gap > -1e29 && gap < -{ARM_MARGIN} * length(origin + t * r));
        previousSelf = gap;
      }}
#endif
      gap = pvenvmapGap(distances, pvenvmapNear, pvenvmapFar, origin + t * r, uv);
      if (gap >= 0.0) {{ crossed = 1; break; }}
      if (!jumped && previousGap > previousT - t && gap < previousGap - (t - previousT))
      {{
        // The ray was within a step of the captured surface, which then jumped away (a
        // near object's edge): grazing it, the ray may have met it in between.  Looked
        // into after the loop.
        jumped = true;
        jumpLo = previousT;
        jumpHi = t;
        jumpGap = previousGap;
      }}
      previousT = t;
      previousGap = gap;
    }}
  }}
  // Bisect the intervals the loop recorded, the reflector's own rim first.
  float tFound, gapFound;
#if PVENVMAP_SELF_LAYER == 1
  if (leftSelf && crossed != 2
      && pvenvmapBisect(selfDistances, pvenvmapSelfNear, pvenvmapSelfFar, origin, r, false,
                        rimLo, rimHi, rimGap, tFound, gapFound))
  {{
    previousT = rimLo; previousSelf = rimGap; t = tFound; gap = gapFound; crossed = 2;
  }}
#endif
  if (jumped && crossed != 2
      && pvenvmapBisect(distances, pvenvmapNear, pvenvmapFar, origin, r, true, jumpLo, jumpHi,
                        jumpGap, tFound, gapFound))
  {{
    // a crossing before the one found, or instead of none
    previousT = jumpLo; previousGap = jumpGap; t = tFound; gap = gapFound; crossed = 1;
  }}
#if PVENVMAP_SELF_LAYER == 1
  if (crossed == 2)
  {{
    float selfMid, selfBeyond;
    float at = pvenvmapRefine(selfDistances, pvenvmapSelfNear, pvenvmapSelfFar, origin, r,
                              previousT, t, previousSelf, gap, selfMid, selfBeyond);
    vec3 hit = origin + at * r;
    if (abs(selfMid) <= {HIT_TOLERANCE} * length(hit))
    {{
      selfHit = true;
      hitPoint = hit;
      hitNormal = normalize(texture(selfColours, pvenvmapCubeMap(hit)).rgb * 2.0 - 1.0);
      return vec3(0.0);
    }}
    return pvenvmapFetch(colours, 0, pvenvmapCubeMap(r));
  }}
#endif
  if (crossed == 1)
  {{
    float gapMid, beyond;
    float at = pvenvmapRefine(distances, pvenvmapNear, pvenvmapFar, origin, r, previousT, t,
                              previousGap, gap, gapMid, beyond);
    vec3 hit = origin + at * r;
    if (abs(gapMid) <= {HIT_TOLERANCE} * length(hit))
    {{
      return pvenvmapSharp(colours, 0, pvenvmapCubeMap(hit));
    }}
    // A depth discontinuity: the ray passed behind a surface the capture
    // point sees, and what it hits is hidden from there.  The caller looks
    // behind near objects (the background layer); failing that, the hidden
    // side most likely belongs to the occluder: its colour is returned.
    hidden = true;
    hitPoint = hit;
    return pvenvmapFetch(colours, 0, pvenvmapCubeMap(origin + beyond * r));
  }}
  return pvenvmapFetch(colours, 0, pvenvmapCubeMap(r));
}}
vec3 pvenvmapLocalized(sampler2D colours, sampler2D distances, sampler2D selfColours,
                       sampler2D selfDistances, sampler2D backColours, sampler2D backDistances,
                       sampler2D shellDistances, vec3 origin, vec3 r)
{{
  bool selfHit, hidden;
  vec3 hit, n, colour = vec3(0.0);
  // Layers not captured are compiled out with the preprocessor: left to the compiler's
  // constant folding, the self layer's code still ran (and cost a quarter of the search)
  // on llvmpipe, which executes branches no lane takes.
#if PVENVMAP_SELF_LAYER == 1
  for (int bounce = 0; bounce < {BOUNCES}; ++bounce)
  {{
    colour = pvenvmapTrace(colours, distances, selfColours, selfDistances, backColours,
                           origin, r, selfHit, hidden, hit, n);
    if (hidden || !selfHit) break;
    // The ray met the reflector itself: bounce off the normal the layer holds.
    r = reflect(r, n);
    origin = hit + pvenvmapBias * sign(dot(r, n)) * n;
  }}
  if (selfHit) return pvenvmapBlack();  // out of bounces, as a chain of mirrors fades
#else
  colour = pvenvmapTrace(colours, distances, selfColours, selfDistances, backColours,
                         origin, r, selfHit, hidden, hit, n);
#endif
#if PVENVMAP_BACK_LAYER != {BACK_NONE}
  // Behind a near object: the background layer, searched once, outside the loop.
  vec3 behind;
  if (hidden
      && pvenvmapTraceBack(distances, backColours, backDistances, shellDistances, hit, r, behind))
  {{
    return behind;
  }}
#endif
  return colour;
}}
"""

HIT_GLSL = """
vec3 pvenvmapHitColour(vec2 hit, sampler2D colours, sampler2D backColours)
{
  // A hit the search recorded (pvenvmapFetch): 0 where no ray was (not for this), 0.5
  // black, else 1 + 2 * layer + u, and v: the one fetch the search's colour was.
  if (hit.x < 0.75) return vec3(0.0);
  if (hit.x < 2.5) return texture(colours, vec2(hit.x - 1.0, hit.y)).rgb;
  return texture(backColours, vec2(hit.x - 3.0, hit.y)).rgb;
}
"""
"""GLSL: the colour of a recorded hit, where the search had a ray (the samplers are
parameters: VTK declares the property's textures after ``//VTK::Light::Dec``)."""

# The start is lifted off the surface on the viewer's side: a mesh whose
# normals disagree with its winding (some isosurfaces) would otherwise start
# its rays inside itself.
LOCALIZED_IMPL = """
  vec3 pvenvmapNormalEye = normalize(normalVCVSOutput);
  if (dot(pvenvmapNormalEye, pvenvmapView) > 0.0) { pvenvmapNormalEye = -pvenvmapNormalEye; }
  vec3 pvenvmapN = pvenvmapEyeToMap * pvenvmapNormalEye;
  vec3 pvenvmapOrigin = pvenvmapEyeToMap * vertexVC.xyz + pvenvmapEyeOrigin
                        + pvenvmapBias * pvenvmapN;
"""
