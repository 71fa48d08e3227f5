#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
static unsigned bitsOf(float f){unsigned u; memcpy(&u,&f,4); return u;}
static float dp4(const float*a,const float*b){return ((a[3]*b[3]+a[2]*b[2])+a[1]*b[1])+a[0]*b[0];}
int main(int argc,char**argv){
  int N = 20000; GLenum mode = argc > 1 && !strcmp(argv[1],"eye") ? GL_EYE_LINEAR : GL_OBJECT_LINEAR;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA,0,0,0,NULL);
  static unsigned char buf[64*64*4];
  OSMesaMakeCurrent(ctx,buf,GL_UNSIGNED_BYTE,64,64);
  unsigned char tex[16]={0};
  glTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,2,2,0,GL_RGBA,GL_UNSIGNED_BYTE,tex);
  glTexParameteri(GL_TEXTURE_2D,GL_TEXTURE_MIN_FILTER,GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  float pl[4][4]; srand(9);
  for (int j=0;j<4;j++) for(int k=0;k<4;k++) pl[j][k]=(float)(rand()/(double)RAND_MAX*2-1);
  GLenum cs[4]={GL_S,GL_T,GL_R,GL_Q};
  for (int j=0;j<4;j++){ glTexGeni(cs[j],GL_TEXTURE_GEN_MODE,mode); glTexGenfv(cs[j], mode==GL_EYE_LINEAR?GL_EYE_PLANE:GL_OBJECT_PLANE, pl[j]); glEnable(GL_TEXTURE_GEN_S+j);}
  float *fbuf = malloc(sizeof(float)*N*12);
  float (*in)[4] = malloc(sizeof(float)*4*N);
  for(int i=0;i<N;i++){ for(int k=0;k<4;k++) in[i][k]=(float)(rand()/(double)RAND_MAX*2-1); in[i][3]=1.0f+0.5f*in[i][3]; }
  glFeedbackBuffer(N*12, GL_3D_COLOR_TEXTURE, fbuf);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  for(int i=0;i<N;i++) glVertex4fv(in[i]);
  glEnd();
  int n = glRenderMode(GL_RENDER);
  int bad=0, cnt=0;
  for(int p=0,i=0;p<n && i<N;i++){
    float w=in[i][3];
    if (fabsf(in[i][0])>w||fabsf(in[i][1])>w||fabsf(in[i][2])>w) continue;
    cnt++;
    for (int j=0;j<4;j++) if (bitsOf(dp4(in[i],pl[j]))!=bitsOf(fbuf[p+8+j])) { if(bad<3) printf("i=%d j=%d mesa %a model %a\n",i,j,fbuf[p+8+j],dp4(in[i],pl[j])); bad++; }
    p+=12;
  }
  printf("%s: points %d, coordinate mismatches %d\n", argv[1]?argv[1]:"obj", cnt, bad);
  return 0;
}
