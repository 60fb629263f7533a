#!/usr/bin/python3
"""Writes a shared sequence's images into a ROS 1 bag with Debian's
python3-rosbag (the reference writer, not uno's code), for tests/rosbag:

  write_rosbag.py FOLDER OUT.bag MODE [--frames N] [--compression none|bz2|lz4]
                  [--topic T] [--extra-topic T] [--camera-info]

MODE: mono8, rgb8, bgr8 (sensor_msgs/Image from the folder's 8-bit grey
PNGs, grey replicated into the colour channels), or compressed
(sensor_msgs/CompressedImage carrying each image file's bytes as they are,
PNG or JPEG). Stamps (header and record) are the times file's decimals,
converted exactly. --extra-topic adds a second image topic. --camera-info
adds the folder's calib.txt (fx fy cx cy [k1 k2 p1 p2 [k3]]) as a
sensor_msgs/CameraInfo on the image topic's sibling camera_info, one per
image."""
import argparse
import os
import struct
import zlib

import genpy
import rosbag
from sensor_msgs.msg import CameraInfo, CompressedImage, Image


def exact_time(text):
    whole, _, frac = text.strip().partition('.')
    return genpy.Time(int(whole), int((frac + '000000000')[:9]))


def png_grey_pixels(data):
    """8-bit grey, non-interlaced PNG -> (width, height, bytes)."""
    assert data[:8] == b'\x89PNG\r\n\x1a\n'
    at, idat, width, height = 8, b'', 0, 0
    while at < len(data):
        length, kind = struct.unpack('>I4s', data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b'IHDR':
            width, height, depth, colour, _, _, interlace = struct.unpack('>IIBBBBB', body)
            assert depth == 8 and colour == 0 and interlace == 0, 'only 8-bit grey PNGs'
        elif kind == b'IDAT':
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    rows, previous = [], bytearray(width)
    for y in range(height):
        kind, line = raw[y * (width + 1)], bytearray(raw[y * (width + 1) + 1:(y + 1) * (width + 1)])
        for x in range(width):
            a = line[x - 1] if x else 0
            b, c = previous[x], previous[x - 1] if x else 0
            if kind == 1: line[x] = (line[x] + a) & 255
            elif kind == 2: line[x] = (line[x] + b) & 255
            elif kind == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, b''.join(rows)


def png_size(data):
    assert data[:8] == b'\x89PNG\r\n\x1a\n', '--camera-info with compressed images: PNG only'
    return struct.unpack('>II', data[16:24])


def message(mode, path, stamp, seq):
    data = open(path, 'rb').read()
    if mode == 'compressed':
        msg = CompressedImage()
        msg.format = 'png' if data[:4] == b'\x89PNG' else 'jpeg'
        msg.data = data
    else:
        width, height, grey = png_grey_pixels(data)
        msg = Image(height=height, width=width, encoding=mode, is_bigendian=0)
        channels = 1 if mode == 'mono8' else 3
        msg.step = width * channels
        msg.data = grey if channels == 1 else bytes(v for v in grey for _ in range(3))
    msg.header.seq, msg.header.stamp, msg.header.frame_id = seq, stamp, 'cam0'
    return msg


def camera_info(folder, width, height, stamp, seq):
    values = [float(v) for l in open(os.path.join(folder, 'calib.txt')) if not l.startswith('#') for v in l.split()]
    fx, fy, cx, cy = values[:4]
    msg = CameraInfo(height=height, width=width, distortion_model='plumb_bob')
    msg.D = (values[4:] + [0.0] * 5)[:5]
    msg.K = [fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0]
    msg.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.P = [fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    msg.header.seq, msg.header.stamp, msg.header.frame_id = seq, stamp, 'cam0'
    return msg


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('folder')
    parser.add_argument('out')
    parser.add_argument('mode', choices=['mono8', 'rgb8', 'bgr8', 'compressed'])
    parser.add_argument('--frames', type=int, default=0)
    parser.add_argument('--compression', default='none')
    parser.add_argument('--topic', default='/cam0/image_raw')
    parser.add_argument('--extra-topic', default='')
    parser.add_argument('--camera-info', action='store_true')
    args = parser.parse_args()
    times = [l for l in open(os.path.join(args.folder, 'times.txt')) if l.strip()]
    images = sorted(os.listdir(os.path.join(args.folder, 'images')))
    count = min(len(times), len(images), args.frames or len(images))
    with rosbag.Bag(args.out, 'w', compression=args.compression) as bag:
        for i in range(count):
            stamp = exact_time(times[i])
            msg = message(args.mode, os.path.join(args.folder, 'images', images[i]), stamp, i)
            bag.write(args.topic, msg, stamp)
            if args.extra_topic:
                bag.write(args.extra_topic, msg, stamp)
            if args.camera_info:
                size = (msg.width, msg.height) if args.mode != 'compressed' else png_size(msg.data)
                info = camera_info(args.folder, size[0], size[1], stamp, i)
                bag.write(args.topic.rsplit('/', 1)[0] + '/camera_info', info, stamp)


if __name__ == '__main__':
    main()
