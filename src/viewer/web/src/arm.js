// One copy of the robot as a scene graph: an Object3D per link, each the child of its parent link,
// with local transform `origin * Rot(axis, sign * q[index] + offset)` (the joint that carries it;
// fixed links keep their origin). The link Object3D's world matrix is the link frame in the robot
// base frame: the page's own forward kinematics, read by the test hook. Visuals hang below the link
// frames, so scaling or hiding them never changes a frame.

import { Group, Quaternion, Vector3 } from 'three';
import { quaternionOf, shapeObject } from './geometry.js';

export class Arm {
  /**
   * @param robot the data's robot
   * @param templates decoded meshes (geometry.decodeMeshes)
   * @param style { material(colour), replace, tint } (geometry.shapeObject)
   */
  constructor(robot, templates, style) {
    this.robot = robot;
    this.root = new Group();
    this.root.name = 'arm';
    this.links = [];
    this.visualGroups = [];
    this.origins = robot.links.map((l) => quaternionOf(l.origin.quaternion));
    this.axes = robot.links.map((l) => (l.joint ? new Vector3(...l.joint.axis).normalize() : null));
    this.turn = new Quaternion();
    for (const link of robot.links) {
      const frame = new Group();
      frame.matrixAutoUpdate = true;
      const t = link.origin.translation;
      frame.position.set(t[0], t[1], t[2]);
      frame.quaternion.copy(quaternionOf(link.origin.quaternion));
      const visuals = new Group();
      for (const v of link.visuals) {
        const o = shapeObject(v.geometry, v.origin, v.colour, templates, style);
        if (o) visuals.add(o);
      }
      frame.add(visuals);
      const parent = link.parent === null ? this.root : this.links[link.parent];
      parent.add(frame);
      this.links.push(frame);
      this.visualGroups.push(visuals);
    }
  }

  /** Poses every movable link at joint vector q (radians) and updates the world matrices. */
  setJoints(q) {
    this.robot.links.forEach((link, i) => {
      if (!link.joint) return;
      const j = link.joint;
      const angle = j.sign * q[j.index] + j.offset;
      this.turn.setFromAxisAngle(this.axes[i], angle);
      this.links[i].quaternion.copy(this.origins[i]).multiply(this.turn);
    });
    this.root.updateMatrixWorld(true);
  }

  /** The world position of the tool link's frame origin. */
  toolPosition() {
    const e = this.links[this.robot.tool_link].matrixWorld.elements;
    return [e[12], e[13], e[14]];
  }

  /** Shows or hides the visuals of link i (its frame, and so its children, stay in place). */
  setLinkVisible(i, visible) {
    this.visualGroups[i].visible = visible;
  }
}
