// Shapes: the embedded meshes (STL, COLLADA, OBJ, decoded once and shared by every copy of the arm)
// and the primitives (box, cylinder, sphere, capsule; cylinders and capsules along their local z as
// in URDF), each placed at its origin in its parent's frame.

import {
  BoxGeometry,
  CapsuleGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshStandardMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
} from 'three';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { ColladaLoader } from 'three/addons/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';

function bytesOf(base64) {
  const s = atob(base64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

/**
 * Decodes every embedded mesh into a template: { object, ownMaterials } where object is a Group
 * and ownMaterials says whether the file brought its materials (COLLADA, OBJ with materials) or
 * takes the visual's colour (STL). A mesh that fails to parse becomes null and is reported.
 */
export function decodeMeshes(meshes, warn) {
  return meshes.map((m, index) => {
    try {
      const bytes = bytesOf(m.data);
      const group = new Group();
      if (m.format === 'stl') {
        const geometry = new STLLoader().parse(bytes.buffer);
        if (!geometry.getAttribute('normal')) geometry.computeVertexNormals();
        const mesh = new Mesh(geometry, new MeshStandardMaterial());
        mesh.userData.takesColour = true;
        group.add(mesh);
      } else if (m.format === 'dae') {
        const text = new TextDecoder().decode(bytes);
        const result = new ColladaLoader().parse(text, '');
        if (!result || !result.scene) throw new Error('not a COLLADA document');
        const scene = result.scene;
        // ColladaLoader turns a Z_UP file into three's Y-up by a -90 degree turn about x; this
        // world is z-up like ROS, so a Z_UP file needs no turn, and a Y_UP one (the COLLADA
        // default) turns +90 degrees about x, as RViz does. The unit scale stays.
        const zUp = Math.abs(scene.rotation.x + Math.PI / 2) < 1e-12;
        scene.rotation.set(zUp ? 0 : Math.PI / 2, 0, 0);
        group.add(scene);
      } else if (m.format === 'obj') {
        const text = new TextDecoder().decode(bytes);
        const obj = new OBJLoader().parse(text);
        obj.traverse((o) => {
          if (o.isMesh) o.userData.takesColour = true;
        });
        group.add(obj);
      } else {
        throw new Error(`unknown mesh format ${m.format}`);
      }
      return group;
    } catch (e) {
      warn(`mesh ${index} (${m.format}) could not be read: ${e.message}`);
      return null;
    }
  });
}

/** A three.js Quaternion from the data's [x, y, z, w]. */
export function quaternionOf(q) {
  return new Quaternion(q[0], q[1], q[2], q[3]);
}

/** Sets an Object3D's local transform to the data's { translation, quaternion }. */
export function placeAt(object, transform) {
  object.position.set(transform.translation[0], transform.translation[1], transform.translation[2]);
  object.quaternion.copy(quaternionOf(transform.quaternion));
}

const primitiveCache = new Map();

/** The shared BufferGeometry of a primitive, in its local frame (cylinder and capsule along z). */
function primitiveGeometry(g) {
  const key = JSON.stringify(g);
  if (primitiveCache.has(key)) return primitiveCache.get(key);
  let geometry;
  if (g.kind === 'box') {
    geometry = new BoxGeometry(g.size[0], g.size[1], g.size[2]);
  } else if (g.kind === 'cylinder') {
    geometry = new CylinderGeometry(g.radius, g.radius, g.length, 40, 1);
    geometry.rotateX(Math.PI / 2);
  } else if (g.kind === 'sphere') {
    geometry = new SphereGeometry(g.radius, 32, 16);
  } else if (g.kind === 'capsule') {
    geometry = new CapsuleGeometry(g.radius, g.length, 8, 32);
    geometry.rotateX(Math.PI / 2);
  } else {
    return null;
  }
  primitiveCache.set(key, geometry);
  return geometry;
}

/**
 * The Object3D of one visual (or scene object shape): its geometry at its origin (scale applied
 * for meshes). `material(colour, takesColour)` gives the material of a mesh whose file has none,
 * or of every mesh when the style replaces the file's own (ghosts). Returns null for a shape that
 * cannot be drawn (a mesh that failed to decode).
 */
export function shapeObject(geometry, origin, colour, templates, style) {
  let object;
  if (geometry.kind === 'mesh') {
    const template = templates[geometry.mesh];
    if (!template) return null;
    object = template.clone(true);
    const s = geometry.scale || [1, 1, 1];
    object.scale.set(s[0], s[1], s[2]);
    object.traverse((o) => {
      if (!o.isMesh) return;
      if (style.replace || o.userData.takesColour) o.material = style.material(colour);
      else if (style.tint) o.material = style.tint(o.material);
    });
  } else {
    const g = primitiveGeometry(geometry);
    if (!g) return null;
    object = new Mesh(g, style.material(colour));
  }
  const holder = new Group();
  if (origin) placeAt(holder, origin);
  holder.add(object);
  return holder;
}

/** The centre of a world-space point list's bounding sphere and its radius. */
export function boundingSphere(points) {
  if (points.length === 0) return { centre: new Vector3(), radius: 1 };
  const min = points[0].clone();
  const max = points[0].clone();
  for (const p of points) {
    min.min(p);
    max.max(p);
  }
  const centre = min.clone().add(max).multiplyScalar(0.5);
  let radius = 0;
  for (const p of points) radius = Math.max(radius, p.distanceTo(centre));
  return { centre, radius: Math.max(radius, 0.05) };
}
