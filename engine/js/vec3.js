// A 3D vector with the methods Mineflayer skills call (the `vec3` package's surface).
export class Vec3 {
  constructor(x = 0, y = 0, z = 0) {
    if (typeof x === "object" && x !== null) {
      ({ x, y, z } = x);
    }
    this.x = x;
    this.y = y;
    this.z = z;
  }

  set(x, y, z) {
    this.x = x;
    this.y = y;
    this.z = z;
    return this;
  }

  update(other) {
    return this.set(other.x, other.y, other.z);
  }

  clone() {
    return new Vec3(this.x, this.y, this.z);
  }

  offset(dx, dy, dz) {
    return new Vec3(this.x + dx, this.y + dy, this.z + dz);
  }

  translate(dx, dy, dz) {
    this.x += dx;
    this.y += dy;
    this.z += dz;
    return this;
  }

  plus(other) {
    return this.offset(other.x, other.y, other.z);
  }

  add(other) {
    return this.translate(other.x, other.y, other.z);
  }

  minus(other) {
    return this.offset(-other.x, -other.y, -other.z);
  }

  subtract(other) {
    return this.translate(-other.x, -other.y, -other.z);
  }

  scaled(factor) {
    return new Vec3(this.x * factor, this.y * factor, this.z * factor);
  }

  multiply(other) {
    return new Vec3(this.x * other.x, this.y * other.y, this.z * other.z);
  }

  floored() {
    return new Vec3(Math.floor(this.x), Math.floor(this.y), Math.floor(this.z));
  }

  rounded() {
    return new Vec3(Math.round(this.x), Math.round(this.y), Math.round(this.z));
  }

  abs() {
    return new Vec3(Math.abs(this.x), Math.abs(this.y), Math.abs(this.z));
  }

  dot(other) {
    return this.x * other.x + this.y * other.y + this.z * other.z;
  }

  norm() {
    return Math.sqrt(this.dot(this));
  }

  normalize() {
    const length = this.norm();
    return length === 0 ? this.clone() : this.scaled(1 / length);
  }

  distanceSquared(other) {
    const dx = this.x - other.x;
    const dy = this.y - other.y;
    const dz = this.z - other.z;
    return dx * dx + dy * dy + dz * dz;
  }

  distanceTo(other) {
    return Math.sqrt(this.distanceSquared(other));
  }

  xzDistanceTo(other) {
    const dx = this.x - other.x;
    const dz = this.z - other.z;
    return Math.sqrt(dx * dx + dz * dz);
  }

  equals(other, epsilon = 0) {
    return Math.abs(this.x - other.x) <= epsilon &&
      Math.abs(this.y - other.y) <= epsilon &&
      Math.abs(this.z - other.z) <= epsilon;
  }

  toArray() {
    return [this.x, this.y, this.z];
  }

  toString() {
    return `(${this.x}, ${this.y}, ${this.z})`;
  }
}
