#version 110
