// The report's GLSL as it writes it (the course report, in Spanish), in the order
// it gives it, typing slips and all: a lesson step shows a part of it beside shaders/phong.frag
// (docs/lessons.md, "code"). phong-demo never compiles this file; `lighting_model:
// report-exact` is its arithmetic, drawn as phong.frag with the mistake catalogue's four report
// slips (shaders/mistakes.json, "models"), and docs/lighting.md says where it goes wrong.

// part: diffuse
//intensidad difusa 2
vec3 Il2 = vec3 (1.0, 0.0, 0.0); // la intensidad puede ser modificada para obtener un color en el foco
vec3 Pl2 = vec3 (-8.0, 0.0, 0.0); //posición de la luz, para ubicarla necesitamos un sistema de referencia
// (supondremos que el sistema de referencia es el sistema de la cámara)
vec3 L = normalize(vec3(view*vec4(Pl, 1.0)-pos));
color += fatt*Il*Kd*dot(N,L);

// part: attenuation
vec3 C = vec3 (1.0, 0.3, 0.0); // k1 valdrá 1 porque sí, k2 es la atenuación lineal y k3 es la
                                //atenuación cuadrática
float d = length (PI);          // distancia desde el vértice hasta su incidencia
float fatt = 1/ (C.x + C.y*d + C.z*pow(d, 2));
color+= fatt*Il*Kd*dot(N,L);

// part: directional
//intensidad direccional
vec3 I13 = vec3 (0.0, 1.0, 0.0); // la intensidad puede ser modificada para obtener un color en el foco
vec3 P13 = vec3 (0.0, 0.0, 6.0); // posición de la luz, para ubicarla necesitamos un sistema de
// referencia (supondremos que el sistema de referencia es el sistema de
// la cámara)
vec3 L3 = normalize(vec3(view*vec4(P13, 0.0)));
color+= fatt3*I13*Kd*dot(N,L3);

// part: spot
vec3 lI4 = vec3 (0.3, 0.5, 0.0); // la intensidad puede ser modificada para obtener un color en el foco
vec3 PI4 = vec3 (0.0, 0.0, 5.0); // posición de la luz, para ubicarla necesitamos un sistema de referencia
vec3 L4 = normalize(vec3(view*vec4(PI4, 1.0)-pos));
vec3 D = normalize(vec3(view*vec4(PI4, 1.0)));
float lp;
float beta = 3.14159/10; // angulo Epsilon
float no = 0.5;
float calculo1 = dot ( D, -L4 );
float calculo2 = cos(beta);
float calculo = (calculo1 - calculo2) / (1 - calculo2)
if ( calculo1 > calculo2 ){ // si D*(-L) > cos (Epsilon)
    lp = pow (calculo , no); // calculo ^ n
}else{
    lp = 0;
}
vec3 idiff = vec3 (Il4*Kd);
color+= Ip*idiff;
